name: a parabola and its osculating circle at the vertex
description: >-
  By hand (checked with sympy in tests/test_contact_derivations.py).  P: y = x^2 has
  curvature 2 at the vertex, so its osculating circle there is K: x^2 + (y - 1/2)^2 = 1/4,
  i.e. x^2 + y^2 - y = 0.  On P the equation of K is x^2 + x^4 - x^2 = x^4: the curves
  meet only at the origin, also over C, with intersection number 4 (4-point contact at a
  vertex), tangential; V has multiplicity 2 there and its cone is the line y = 0 doubled.
variables: [x, y]
equations:
  - (y - x^2) * (x^2 + (y - 1/2)^2 - 1/4)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [1, 1]
  modes_smooth: [true, true]
  singular_points: 1
  real_singular_points: 1
  points:
    - coordinates: ["0", "0"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [4]
      tangential_pairs: 1
