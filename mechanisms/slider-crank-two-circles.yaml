name: slider-crank on two circles
source: >-
  S. Piipponen, A. Müller, E. Hyry, J. Tuomela, "Application of intersection theory
  to singularity and motion mode analysis of mechanisms", Sec. 3.1 (slider on the
  union of two circles of radius 1/2 centred at (1, 1/2) and (1, -1/2))
description: >-
  A planar 2R chain with unit links whose end point (x, y) must stay on the union
  of two circles; (c_i, s_i) are cos and sin of the joint angles.
variables: [c1, s1, c2, s2, x, y]
angles: [[c1, s1], [c2, s2]]
parameters:
  r: 1/2
equations:
  - c1 + c2 - x
  - s1 + s2 - y
  - ((x - 1)^2 + (y - r)^2 - r^2) * ((x - 1)^2 + (y + r)^2 - r^2)
expected:
  radical: true
  prime: false
  modes: 2
  real_motions: 2
  mode_dimensions: [1, 1]
  modes_smooth: [true, true]
  singular_points: 2
  real_singular_points: 2
  points:
    - coordinates: ["1/2", "-sqrt(3)/2", "1/2", "sqrt(3)/2", "1", "0"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [2]
      tangential_pairs: 1
    - coordinates: ["1/2", "sqrt(3)/2", "1/2", "-sqrt(3)/2", "1", "0"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [2]
      tangential_pairs: 1
drawing:                        # the slider B = (x, y) = A + (c2, s2) in its two-circle slot
  points: {O: [0, 0], A: [c1, s1], B: [x, y]}
  links: [[O, A], [A, B]]
  ground: [O]
  circles: [[1, r, r], [1, -r, r]]
  axes: [x, y]
