name: 4-bar with links 1, l2, 1 on a ground of length 1
source: >-
  S. Piipponen, A. Müller, E. Hyry, J. Tuomela, "Application of intersection theory
  to singularity and motion mode analysis of mechanisms", Sec. 3.2 (l2 = 1); M. Kapovich,
  J. J. Millson, J. Differential Geometry 42(1):133-164, 1995 (the c-space of a planar
  polygon is smooth unless a signed sum of its side lengths vanishes)
description: >-
  The paper's equal-link 4-bar with the coupler's length l2 free in (0, 10) (run it with
  'mmode design').  Expected, by hand: the c-space of the polygon with sides 1, l2, 1, 1
  is singular exactly where 1 +- l2 +- 1 +- 1 = 0 (Kapovich-Millson), that is l2 in
  {1, 3} inside the range (and -1, -3 outside it); eliminating the configuration
  variables from the equations and the 5x5 minors of their Jacobian gives the same,
  (l2 - 1)(l2 - 3)(l2 + 1)(l2 + 3).  At l2 = 1 the paper's three modes meet transversally
  at three points; at l2 = 3 the real c-space is the single folded configuration; for
  l2 > 3 the loop cannot close (no real configuration); elsewhere one smooth mode.
variables: [c1, s1, c2, s2, c3, s3]
angles: [[c1, s1], [c2, s2], [c3, s3]]
parameters:
  l2: {from: 0, to: 10}
equations:
  - c1 + l2*c2 + c3 - 1
  - s1 + l2*s2 + s3
