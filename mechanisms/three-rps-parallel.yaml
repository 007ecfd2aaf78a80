name: 3-RPS parallel manipulator (parallel form, equilateral base and platform, h = 1/2)
source: >-
  J. Schadlbauer, D. R. Walter, M. L. Husty, "The 3-RPS parallel manipulator from an
  algebraic viewpoint", Mechanism and Machine Theory 75 (2014) 161-176 (two 3-DOF
  operation modes).
description: >-
  The 3-RPS of three-rps.yaml written by its base and platform points and its legs,
  mmode deriving the equations. Base in the plane x + y + z = 0 so that the equilateral
  triangle is rational: A_i = 3 e_i - (1, 1, 1), circumradius sqrt 6 about 0; each
  revolute axis tangent to the base circle, u_i = (1, 1, 1) x A_i / 3; the platform
  points are the same triangle scaled by h = 1/2 in the platform frame. The prismatic
  joints are free (no length), so each leg says only that its spherical joint stays in
  the plane through A_i normal to u_i. The expected facts are three-rps.yaml's hand
  derivation (two operation modes of 3 DOF, q1 + q2 + q3 = 0 and q0 = 0, smooth,
  meeting in a 2-dimensional singular set); tests/test_spatial.py checks that the two
  specs give the same equations and the same analysis.
spatial_linkage:
  parallel:
    base: {A1: [2, -1, -1], A2: [-1, 2, -1], A3: [-1, -1, 2]}
    platform: {B1: [1, -1/2, -1/2], B2: [-1/2, 1, -1/2], B3: [-1/2, -1/2, 1]}
    legs:
      - {base: A1, platform: B1, joints: R-P-S, axis: [0, 1, -1]}
      - {base: A2, platform: B2, joints: R-P-S, axis: [-1, 0, 1]}
      - {base: A3, platform: B3, joints: R-P-S, axis: [1, -1, 0]}
expected:
  radical: true
  prime: false
  modes: 2
  operation_modes: 2
  mode_dimensions: [3, 3]
  modes_smooth: [true, true]
  real_motions: 2
  singular_points: 0
  singular_set_dimensions: [2]
