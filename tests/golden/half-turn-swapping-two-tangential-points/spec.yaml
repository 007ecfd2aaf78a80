name: two singular points swapped by the half-turn, one tangential pair at each
description: >-
  Half-angle parameters (c, s) with the unit constraint c^2 + s^2 - 1 (mmode adds it)
  and a slide x, with (x - 1 - c)(x - 1 + c)(x - 1 - c*s) = 0: on the cylinder
  c^2 + s^2 = 1 three conics, A: x = 1 + c, B: x = 1 - c and C: x = 1 + c*s (each the
  graph of a function over the circle, so prime over Q and smooth). (c, s) -> -(c, s)
  fixes the equations, maps A to B and C to itself: 3 primes, 2 operation modes.
  By hand the modes meet only where c = 0 (A, B: c = -c; A, C: c(1 - s) = 0; B, C:
  c(1 + s) = 0, and s = +-1 forces c = 0), so at the two points q+ = (0, 1, 1) and
  q- = (0, -1, 1), which the sign change swaps. At q+, in coordinates centred there
  (c, s - 1, x - 1), the tangent plane of the cylinder is s = 0 and the tangents are
  A: x = c, B: x = -c, C: x = s c = c; along the circle s - 1 = -c^2/2 + ..., so
  C - A = c(1 - s) = c^3/2 + ...: A and C are tangent with contact order 3. Each mode
  is a smooth curve (Cohen-Macaulay), so i = length(O/(I_A + I_C)) =
  length O/(c (1 - s), x - 1 - c, c^2 + s^2 - 1) = 3 (s - 1 = -c^2 times a unit),
  tangential; A, B and B, C cross (i = 1). V has three smooth branches through q+:
  multiplicity 3; its tangent cone is that of the product (x-1-c)(x-1+c)(x-1-cs) in
  the tangent plane, (s, (x - c)^2 (x + c)): the double line x = c (A and C) and the
  line x = -c (B). At q- the same with c -> -c: the tangents are A: x = c, B: x = -c,
  C: x = s c = -c, so B and C are tangent (i = 3), the cone is (s, (x + c)^2 (x - c)).
variables: [c, s, x]
rotations: [[c, s]]
equations:
  - (x - 1 - c)*(x - 1 + c)*(x - 1 - c*s)
expected:
  modes: 3
  operation_modes: 2
  mode_dimensions: [1, 1, 1]
  modes_smooth: [true, true, true]
  real_motions: 3
  singular_points: 2
  real_singular_points: 2
  points:
    - coordinates: ["0", "1", "1"]
      modes: 3
      multiplicity: 3
      intersection_multiplicities: [1, 1, 3]
      tangential_pairs: 1
    - coordinates: ["0", "-1", "1"]
      modes: 3
      multiplicity: 3
      intersection_multiplicities: [1, 1, 3]
      tangential_pairs: 1
