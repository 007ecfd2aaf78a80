name: 4-bar linkage with equal links
source: >-
  S. Piipponen, A. Müller, E. Hyry, J. Tuomela, "Application of intersection theory
  to singularity and motion mode analysis of mechanisms", Sec. 3.2 (joint 4 as cut joint)
description: >-
  A planar 4-bar whose four links all have length 1; (c_i, s_i) are cos and sin of
  the absolute angles of the three moving links, and the loop closes on the
  ground link from (0, 0) to (1, 0).
variables: [c1, s1, c2, s2, c3, s3]
angles: [[c1, s1], [c2, s2], [c3, s3]]
equations:
  - c1 + c2 + c3 - 1
  - s1 + s2 + s3
expected:
  radical: true
  prime: false
  modes: 3
  real_motions: 3
  mode_dimensions: [1, 1, 1]
  modes_smooth: [true, true, true]
  singular_points: 3
  points:
    - coordinates: ["1", "0", "-1", "0", "1", "0"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [1, 1]
      intersection_multiplicities: [1]
      tangential_pairs: 0
drawing:                        # the links as the equations have them: O -> A -> B -> D
  points: {O: [0, 0], A: [c1, s1], B: [c1 + c2, s1 + s2], D: [1, 0]}
  links: [[O, A], [A, B], [B, D]]
  ground: [O, D]
