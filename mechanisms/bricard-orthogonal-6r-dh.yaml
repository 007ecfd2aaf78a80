name: orthogonal Bricard 6R linkage (Denavit-Hartenberg form, unit links)
source: >-
  R. Bricard, "Memoire sur la theorie de l'octaedre articule", J. Math. Pures Appl.
  (5) 3 (1897) 113-148; J. E. Baker, "An analysis of the Bricard linkages", Mech. Mach.
  Theory 15 (1980) 267-286 (orthogonal Bricard: zero offsets, twists alternately 90 and
  270 degrees, a1^2 + a3^2 + a5^2 = a2^2 + a4^2 + a6^2); T. Arponen, S. Piipponen,
  J. Tuomela, "Analysis of singularities of a benchmark problem", Multibody Syst. Dyn.
  19(3) (2008) 227-253 (the configuration space is a smooth closed curve).
description: >-
  The orthogonal Bricard linkage of bricard-orthogonal-6r.yaml written by its
  Denavit-Hartenberg parameters as Baker publishes them (every a_i = 1, d_i = 0,
  alpha_i = 90 degrees for odd i and -90 degrees for even i), mmode deriving the
  loop-closure equations T1 ... T6 = I, T_i = Rz(theta_i) Tx(a_i) Rx(alpha_i).
  The expected facts are those of bricard-orthogonal-6r.yaml (one smooth 1-DOF mode,
  no singular point); tests/test_spatial.py checks that the two specs give the same
  ideal and the same analysis.
spatial_linkage:
  loop:
    - {a: 1, twist: [0, 1]}
    - {a: 1, twist: [0, -1]}
    - {a: 1, twist: [0, 1]}
    - {a: 1, twist: [0, -1]}
    - {a: 1, twist: [0, 1]}
    - {a: 1, twist: [0, -1]}
expected:
  modes: 1
  mode_dimensions: [1]
  modes_smooth: [true]
  singular_points: 0
  real_singular_points: 0
