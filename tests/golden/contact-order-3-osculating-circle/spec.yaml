name: a parabola and its osculating circle at a general point
description: >-
  By hand (checked with sympy in tests/test_contact_derivations.py).  P: y = x^2 at
  (1/2, 1/4): y' = 1, y'' = 2, so the centre of curvature is (x - y'(1 + y'^2)/y'',
  y + (1 + y'^2)/y'') = (-1/2, 5/4) and the radius squared (1 + y'^2)^3 / y''^2 = 2: the
  osculating circle K: (x + 1/2)^2 + (y - 5/4)^2 = 2.  On P the equation of K is
  x^4 - 3/2 x^2 + x - 3/16 = (x - 1/2)^3 (x + 3/2): 3-point contact at (1/2, 1/4)
  (i = 3, tangential: both are tangent to y = x - 1/4, the doubled line of the cone) and a
  transversal crossing at (-3/2, 9/4) (i = 1, the cone two lines).  Both curves are
  smooth, V has multiplicity 2 at both points.
variables: [x, y]
equations:
  - (y - x^2) * ((x + 1/2)^2 + (y - 5/4)^2 - 2)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [1, 1]
  modes_smooth: [true, true]
  singular_points: 2
  real_singular_points: 2
  points:
    - coordinates: ["1/2", "1/4"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [3]
      tangential_pairs: 1
    - coordinates: ["-3/2", "9/4"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [1, 1]
      intersection_multiplicities: [1]
      tangential_pairs: 0
