name: a quadric cone and a curve through its vertex tangent to a ruling
description: >-
  By hand (checked with sympy in tests/test_contact_derivations.py).  S: z^2 = x^2 + y^2,
  a surface singular only at its vertex (multiplicity 2), and the smooth curve
  C: (t, t^2, t) through the vertex, tangent to the ruling x = z, y = 0.  On C the equation
  of S is t^2 - t^2 - t^4 = -t^4: they meet only at the origin, with intersection
  number 4 > 2 = e(S) e(C), tangential.  S is a singular surface, which mmode does not take
  as Cohen-Macaulay: the delta-adic route.  V has multiplicity 2 there (the surface, the
  top-dimensional mode).
variables: [x, y, z]
equations:
  - (z^2 - x^2 - y^2) * (y - x^2)
  - (z^2 - x^2 - y^2) * (z - x)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [2, 1]
  modes_smooth: [false, true]
  singular_points: 1
  real_singular_points: 1
  points:
    - coordinates: ["0", "0", "0"]
      modes: 2
      multiplicity: 2
      intersection_multiplicities: [4]
      tangential_pairs: 1
