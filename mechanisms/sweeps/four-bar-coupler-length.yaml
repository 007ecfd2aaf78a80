name: 4-bar with links 1, l2, 1 on a ground of length 1
source: >-
  S. Piipponen, A. Müller, E. Hyry, J. Tuomela, "Application of intersection theory
  to singularity and motion mode analysis of mechanisms", Sec. 3.2 (l2 = 1); M. Kapovich,
  J. J. Millson, J. Differential Geometry 42(1):133-164, 1995 (smooth unless a signed sum
  of the lengths vanishes)
description: >-
  The paper's equal-link 4-bar with the coupler's length l2 swept around 1 (run it with
  'mmode sweep').  The c-space is singular exactly where a signed sum +-1 +-l2 +-1 +-1
  vanishes, that is at l2 = 1 and l2 = 3 (Kapovich-Millson); in 1/2..2 only at l2 = 1,
  where it splits into the paper's three modes meeting transversally at three points.
variables: [c1, s1, c2, s2, c3, s3]
angles: [[c1, s1], [c2, s2], [c3, s3]]
parameters:
  l2: {from: 1/2, to: 2, step: 1/4}
equations:
  - c1 + l2*c2 + c3 - 1
  - s1 + l2*s2 + s3
