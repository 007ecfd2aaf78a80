name: a cusp and a circle tangent to its cuspidal tangent
description: >-
  By hand (checked with sympy in tests/test_contact_derivations.py).  The cusp
  C: y^2 = x^3, parametrised by (t^2, t^3), and the circle K: x^2 + y^2 - 2y = 0 (centre
  (0, 1), tangent to y = 0 at the origin).  On C the equation of K is
  t^4 + t^6 - 2 t^3 = t^3 (t - 1) (t^2 + t + 2): at the origin i = 3 > 2 = e(C) e(K),
  tangential (V has multiplicity 3, its cone y^3: the line y = 0 three times); at (1, 1)
  (t = 1) and at the two complex points t = (-1 +- i sqrt 7)/2 the curves cross, i = 1.
variables: [x, y]
equations:
  - (y^2 - x^3) * (x^2 + y^2 - 2*y)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [1, 1]
  modes_smooth: [false, true]
  singular_points: 4
  real_singular_points: 2
  points:
    - coordinates: ["0", "0"]
      modes: 2
      multiplicity: 3
      tangent_cone_components: [3]
      intersection_multiplicities: [3]
      tangential_pairs: 1
    - coordinates: ["1", "1"]
      modes: 2
      multiplicity: 2
      intersection_multiplicities: [1]
      tangential_pairs: 0
