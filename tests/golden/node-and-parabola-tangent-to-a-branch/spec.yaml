name: a nodal cubic and a parabola tangent to one of its branches
description: >-
  By hand (checked with sympy in tests/test_contact_derivations.py).  N: y^2 = x^2 (x + 1)
  has a node at the origin (multiplicity 2, tangents y = x and y = -x); its branch
  y = x sqrt(1 + x) = x + x^2/2 - x^3/8 + ... agrees with the parabola P: y = x + x^2/2 to
  second order.  On P the equation of N is (x + x^2/2)^2 - x^2 (x + 1) = x^4/4: they meet
  only at the origin (also over C), i = 4 > 2 = e(N) e(P), tangential.  V has
  multiplicity 3 there, its cone (y - x)^2 (y + x): the line y = x twice, y = -x once.
variables: [x, y]
equations:
  - (y^2 - x^2*(x + 1)) * (y - x - x^2/2)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [1, 1]
  modes_smooth: [false, true]
  singular_points: 1
  real_singular_points: 1
  points:
    - coordinates: ["0", "0"]
      modes: 2
      multiplicity: 3
      tangent_cone_components: [1, 2]
      intersection_multiplicities: [4]
      tangential_pairs: 1
