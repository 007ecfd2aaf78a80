name: 2R dyad in a slot of a parabola and its osculating circle at the vertex
source: >-
  mmode issue 11; a slot mechanism of the kind of S. Piipponen, A. Mueller, E. Hyry,
  J. Tuomela, Sec. 3.1, with two curves in 4-point contact
description: >-
  A planar 2R chain with unit links, (c_i, s_i) the cos and sin of the joint angles, whose
  tip (x, y) runs in a slot made of the parabola P: y = 1 + (x - 1)^2 and its osculating
  circle at the vertex, K: (x - 1)^2 + (y - 3/2)^2 = 1/4 (radius 1/(curvature 2) = 1/2).
  Facts by hand (checked with sympy in tests/test_contact_derivations.py).  On P, with
  t = x - 1, the equation of K is t^2 + (t^2 - 1/2)^2 - 1/4 = t^4: the curves meet only at
  (1, 1), also over C, with intersection number 4.  The c-space is F^-1(P) u F^-1(K) for
  F(z1, z2) = z1 + z2 on the torus |z1| = |z2| = 1; dF has rank 2 unless z2 = +-z1, so a
  mode F^-1(C) is smooth except over points where C passes through 0 (z2 = -z1; neither
  curve does) or is tangent to the circle x^2 + y^2 = 4 (z2 = z1): K is not (its centre is
  at distance sqrt(13)/2 from 0, neither 2 + 1/2 nor 2 - 1/2), nor is P (the quartic
  x^2 + (1 + (x - 1)^2)^2 - 4 has no double root: nonzero discriminant).  Both curves cross
  that circle, so each preimage is a branched double cover, irreducible: two smooth modes,
  each a real motion.  They meet over (1, 1) only, at the two assembly modes
  q1 = (0, 1, 1, 0, 1, 1) and q2 = (1, 0, 0, 1, 1, 1), which the symmetry
  (c1, s1) <-> (c2, s2) of the equations exchanges.  There z2 != +-z1, so F is a local
  isomorphism onto a neighbourhood of (1, 1), and i_q(V1, V2) = 4 at both, tangential
  (both modes have the tangent of y = 1); V has multiplicity 2 and its tangent cone is
  that line doubled, H(n) = 4 C(n + 1, 2) = 2 n^2 + 2 n.  The ideal is radical: on the
  smooth surface of the two unit circles each factor of the slot equation vanishes to
  first order along its own smooth preimage, and the two share no component.  With the modes' reduced Groebner
  bases as local generators the second point did not finish in 100 s (issue 11).
variables: [c1, s1, c2, s2, x, y]
angles: [[c1, s1], [c2, s2]]
equations:
  - c1 + c2 - x
  - s1 + s2 - y
  - (y - 1 - (x - 1)^2) * ((x - 1)^2 + (y - 3/2)^2 - 1/4)
expected:
  radical: true
  prime: false
  modes: 2
  mode_dimensions: [1, 1]
  modes_smooth: [true, true]
  real_motions: 2
  singular_points: 2
  real_singular_points: 2
  points:
    - coordinates: ["0", "1", "1", "0", "1", "1"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [4]
      tangential_pairs: 1
    - coordinates: ["1", "0", "0", "1", "1", "1"]
      modes: 2
      multiplicity: 2
      tangent_cone_components: [2]
      intersection_multiplicities: [4]
      tangential_pairs: 1
