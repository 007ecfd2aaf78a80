name: Tsai 3-UPU translational parallel manipulator (unit quaternion)
source: >-
  D. R. Walter, M. L. Husty, "Kinematic analysis of the TSAI 3-UPU parallel manipulator
  using algebraic methods", Proc. 13th World Congress in Mechanism and Machine Science
  (IFToMM), Guanajuato, Mexico, 19-25 June 2011, paper IMD-123 (abstract: besides the
  translational mode the manipulator has four other operation modes); the same
  manipulator as tsai-3upu.yaml, with the rotation as a unit quaternion instead of the
  chart x0 + x1 = 1.
description: >-
  The geometry and the three leg equations are those of tsai-3upu.yaml (derived there;
  recomputed from the geometry in tests/test_derivations_spatial.py): base joints
  A_i = 3 e_i - (1,1,1), platform joints b_i = A_i/2, U-joint axes a_i = (1,1,1) x A_i / 3
  on both sides, leg i closing exactly when det[a_i, R a_i, R b_i + t - A_i] = 0. With
  R = Q(x)/N(x) that determinant is 2/N times the equation below, which is homogeneous
  of degree 2 in x = (x0, x1, x2, x3) and linear in t = (y1, y2, y3); here the rotation
  is a unit quaternion, x0^2+x1^2+x2^2+x3^2 = 1 (x and -x the same pose) in place of the
  chart. Hand analysis: the equations are M(x) t = c(x) with
  det M = -2 x0 (x1+x2+x3) N (x1^2+x2^2+x3^2 - x1 x2 - x1 x3 - x2 x3); where det M != 0
  the translation is unique, so V there is the graph of a rational map on an open part
  of the unit sphere N = 1 (an irreducible quadric): one prime G, 3-dimensional, with
  every orientation (the big mode). Four more modes, each checked by hand: T+ and T-,
  x = (1,0,0,0) and x = (-1,0,0,0): R = I, R a_i = a_i, every t (the translational mode;
  two primes over Q, exchanged by x -> -x); H: x0 = 0, x1 = x2 = x3, 3 x3^2 = 1 (one
  prime over Q, the two points +-(0,1,1,1)/sqrt 3 are conjugate): the half-turn about the
  base normal n0 = (1,1,1), where n.a_i = 0 makes R a_i = -a_i, every t; F: x0 = 0,
  x1+x2+x3 = 0, t.n0 = 0: half-turns about an axis n in the base plane, for which the
  equation is (n.a_i) det[a_i, n, t - 3 A_i/2] (R v = 2 (n.v) n - v) and all of
  a_i, n, t, A_i lie in the base plane, so the determinant vanishes (1 + 2 DOF); P:
  x1 = x2 = x3, t.n0 = 0: rotations about n0 and translations in the base plane, a
  planar motion, where a_i, R a_i and R b_i + t - A_i all lie in the base plane (1 + 2
  DOF). Each of T+, T-, H is a point times C^3, F and P a smooth conic (a definite form,
  so a real ellipse) times a plane: all 3-dimensional, all real motions; G is real too
  (any real rotation off det M = 0 has a real t, and G is a graph, so smooth, there). That these are all (every point with
  det M = 0 lies in one of them or in G) was checked with Singular's minAssGTZ by hand,
  outside mmode, on V + (f) for each factor f of det M (over Q(w), w^2 + w + 1 = 0, for
  the last one, which splits into two conjugate planes there): besides T+-, H, F and P
  only 2-dimensional primes, which lie in some mode of V (every component of V has
  dimension at least 6 - 3 = 3) and so in G. Under x -> -x the equations are even, so G,
  H, F and P are fixed and T+, T- exchanged: 6 primes over Q, 5 operation modes, as
  Walter and Husty count them (the chart form's 5 modes: x0 + x1 = 1 meets each
  operation mode once).
variables: [x0, x1, x2, x3, y1, y2, y3]
rotations: [[x0, x1, x2, x3]]
equations:
  - 2*x0*x1*y1 - 2*x0*x1 + x0*x2*y2 + x0*x2*y3 + x0*x2 + x0*x3*y2 + x0*x3*y3 + x0*x3 - x1*x2*y2 - x1*x2*y3 - 3*x1*x2 + x1*x3*y2 + x1*x3*y3 + 3*x1*x3 + x2^2*y1 - 3*x2^2 - x3^2*y1 + 3*x3^2
  - x0*x1*y1 + x0*x1*y3 + x0*x1 + 2*x0*x2*y2 - 2*x0*x2 + x0*x3*y1 + x0*x3*y3 + x0*x3 - x1^2*y2 + 3*x1^2 + x1*x2*y1 + x1*x2*y3 + 3*x1*x2 - x2*x3*y1 - x2*x3*y3 - 3*x2*x3 + x3^2*y2 - 3*x3^2
  - x0*x1*y1 + x0*x1*y2 + x0*x1 + x0*x2*y1 + x0*x2*y2 + x0*x2 + 2*x0*x3*y3 - 2*x0*x3 + x1^2*y3 - 3*x1^2 - x1*x3*y1 - x1*x3*y2 - 3*x1*x3 - x2^2*y3 + 3*x2^2 + x2*x3*y1 + x2*x3*y2 + 3*x2*x3
  - x0^2 + x1^2 + x2^2 + x3^2 - 1
expected:
  # The whole analysis finishes (the local steps too: Lazard's method at its points,
  # the few generators of its big mode made once); the facts are those derived above.
  modes: 6
  operation_modes: 5
  mode_dimensions: [3, 3, 3, 3, 3, 3]
  real_motions: 6
