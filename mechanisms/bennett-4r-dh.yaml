name: Bennett 4R linkage (Denavit-Hartenberg form)
source: >-
  G. T. Bennett, "A new mechanism", Engineering 76 (1903) 777-778; G. T. Bennett,
  "The skew isogram mechanism", Proc. London Math. Soc. (2) 13 (1914) 151-173
  (mobility 1 under a1 = a3 = a, a2 = a4 = b, alpha1 = alpha3 = alpha,
  alpha2 = alpha4 = beta, a / sin(alpha) = b / sin(beta), zero offsets).
description: >-
  The Bennett linkage of bennett-4r.yaml written by its Denavit-Hartenberg parameters
  as Bennett publishes them, mmode deriving the loop-closure equations
  (T1 T2 T3 T4 = I, T_i = Rz(theta_i) Tx(a_i) Rx(alpha_i)). Design: a = 4, b = 5,
  (cos, sin)(alpha) = (3/5, 4/5), beta = 90 degrees, so a / sin(alpha) =
  b / sin(beta) = 5 (Bennett's condition). The expected facts are bennett-4r.yaml's
  hand derivation (one 1-DOF mode tan(theta1/2) tan(theta2/2) = 3, a smooth rational
  curve, no singular configuration); tests/test_spatial.py checks that the two specs
  give the same ideal and the same analysis.
spatial_linkage:
  loop:
    - {a: 4, twist: [3/5, 4/5]}
    - {a: 5, twist: [0, 1]}
    - {a: 4, twist: [3/5, 4/5]}
    - {a: 5, twist: [0, 1]}
expected:
  modes: 1
  mode_dimensions: [1]
  modes_smooth: [true]
  singular_points: 0
  real_singular_points: 0
