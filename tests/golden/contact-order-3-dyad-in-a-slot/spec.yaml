name: 2R dyad in a slot of a parabola and its osculating circle at a general point
description: >-
  By hand (checked with sympy in tests/test_contact_derivations.py).  A 2R chain with unit
  links, (c_i, s_i) the cos and sin of the joint angles, its tip (x, y) in a slot made of
  P: y = x^2 - x + 1 and its osculating circle at (1, 1), K: x^2 + (y - 2)^2 = 2 (there
  y' = 1, y'' = 2: centre (1 - 1*2/2, 1 + 2/2) = (0, 2), radius squared 2^3/4 = 2).  On P,
  with t = x - 1/2, the equation of K is (t - 1/2)^3 (t + 3/2): 3-point contact at (1, 1),
  a crossing at (-1, 3).  As for the slot of mechanisms/slider-crank-osculating-slot.yaml,
  the modes are the preimages F^-1(P), F^-1(K) under F(z1, z2) = z1 + z2 on the torus of
  the two unit circles, smooth since neither curve passes through 0 or is tangent to
  x^2 + y^2 = 4 (P: the quartic x^2 + (x^2 - x + 1)^2 - 4 has nonzero discriminant; K: its
  centre is at distance 2 from 0, neither 2 + sqrt 2 nor 2 - sqrt 2), and irreducible (both
  cross that circle).  Over (1, 1) lie the real points (0, 1, 1, 0, 1, 1) and
  (1, 0, 0, 1, 1, 1), exchanged by (c1, s1) <-> (c2, s2), where F is a local isomorphism
  (z2 != +-z1): i = 3, tangential, multiplicity 2, the cone a doubled line.  Over (-1, 3)
  (x^2 + y^2 = 10 > 4) lie two complex points, i = 1.  So 4 singular points, 2 real.  With
  the Groebner bases as local generators both real points stalled (issue 11).
variables: [c1, s1, c2, s2, x, y]
angles: [[c1, s1], [c2, s2]]
equations:
  - c1 + c2 - x
  - s1 + s2 - y
  - (y - x^2 + x - 1) * (x^2 + (y - 2)^2 - 2)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [1, 1]
  modes_smooth: [true, true]
  real_motions: 2
  singular_points: 4
  real_singular_points: 2
  points:
    - coordinates: ["0", "1", "1", "0", "1", "1"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [3]
      tangential_pairs: 1
    - coordinates: ["1", "0", "0", "1", "1", "1"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [3]
      tangential_pairs: 1
