name: two planes and a circle, with a doubled direction
description: >-
  The equations do not generate the radical: z^2 and z*(x^2 - y^2) are in the ideal,
  z is not (the ideal has no element of degree 1), so the instantaneous DOF of the
  equations and of the radical (z, x*y*w, x*y*(x^2 + y^2 - 2)) are both reported.
  By hand: the c-space is z = 0 and x*y*w = x*y*(x^2 + y^2 - 2) = 0: the planes
  V(z, x) and V(z, y) (2 DOF each, smooth) meeting along the w-axis, and the circle
  z = w = 0, x^2 + y^2 = 2 (1 DOF, smooth), which meets V(z, x) at (0, +-sqrt 2, 0, 0)
  and V(z, y) at (+-sqrt 2, 0, 0, 0), transversally (the circle's tangent there, the x
  resp. y direction, is not in the plane's), each pair of points a Galois orbit over
  Q(sqrt 2).  Jacobians by hand (rows: z^2, z*(x^2 - y^2), x*y*w, x^3*y + x*y^3 -
  2*x*y; columns x, y, z, w): at (0, +-sqrt 2, 0, 0) the rows are 0, (0, 0, -2, 0),
  (0, 0, 0, 0) and (y*(3x^2 + y^2 - 2), x*(x^2 + 3y^2 - 2), 0, 0) = 0: rank 1, 3
  instantaneous DOF; the radical's z gives (0, 0, 1, 0), its other two rows are the
  same zeros: rank 1, 3 DOF (the plane's two directions and the circle's).  At
  (+-sqrt 2, 0, 0, 0) the same with x and y swapped (x^2 - y^2 = 2): 3 and 3.  At
  every point (0, 0, 0, c) of the w-axis every row of the equations vanishes (each
  is in (x, y, z)^2 there): rank 0, 4 DOF; the radical's z: rank 1, 3 DOF (the two
  planes span x, y, w), so the equations count the doubled z direction, the radical
  does not.  sympy's Jacobian ranks at these points agree (tests/test_mobility.py).
variables: [x, y, z, w]
equations:
  - z^2
  - z*(x^2 - y^2)
  - x*y*w
  - x*y*(x^2 + y^2 - 2)
expected:
  radical: false
  prime: false
  modes: 3
  mode_dimensions: [1, 2, 2]
  modes_smooth: [true, true, true]
  real_motions: 3
  singular_set_dimensions: [1]
  singular_points: 4
  real_singular_points: 4
  points:
    - coordinates: ["0", "sqrt(2)", "0", "0"]
      modes: 2
      multiplicity: 1
      intersection_multiplicities: [1]
      tangential_pairs: 0
    - coordinates: ["sqrt(2)", "0", "0", "0"]
      modes: 2
      multiplicity: 1
      intersection_multiplicities: [1]
      tangential_pairs: 0
  along:
    - dimension: 1
      modes: 2
      multiplicity: 2
      intersection_multiplicities: [1]
      tangential_pairs: 0
