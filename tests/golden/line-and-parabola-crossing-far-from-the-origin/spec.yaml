name: a line and a parabola crossing far from the origin
description: >-
  By hand: (y + 1000)*((x - 1000)^2 - 2 - (y + 1000)) = 0 in the plane is the line
  y = -1000 and the parabola y = (x - 1000)^2 - 1002, 1 DOF each, both smooth.  They
  meet where (x - 1000)^2 = 2: at x = 1000 +- sqrt 2, y = -1000, one Galois orbit
  over Q(sqrt 2).  There the line's tangent (1, 0) and the parabola's (1, 2(x -
  1000)) = (1, +-2 sqrt 2) differ: a transversal crossing, multiplicity 2, the tangent
  cone two distinct lines, intersection multiplicity 1.  The points' field is written
  small: x - 1000 = +-sqrt 2 has a^2 - 2 (x itself has a^2 - 2000 a + 999998, the
  constant 1000 being no part of the field).
variables: [x, y]
equations: ["(y + 1000)*((x - 1000)^2 - 2 - (y + 1000))"]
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
    - coordinates: ["1000 + sqrt(2)", "-1000"]
      modes: 2
      multiplicity: 2
      tangent_cone_lines: 2
      intersection_multiplicities: [1]
      tangential_pairs: 0
    - coordinates: ["1000 - sqrt(2)", "-1000"]
      modes: 2
      multiplicity: 2
      tangent_cone_lines: 2
      intersection_multiplicities: [1]
      tangential_pairs: 0
