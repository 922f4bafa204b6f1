# True-bicuspid aortic valve, paper case 1.2d (valvegen-spec.md §10, commit 38d07aa).
# Commit title (rest free edge cm / radial rest height cm): 3.0 / 1.69.
# Only the three decreasing-tension coefficients and the free-edge clamp differ between cases;
# everything else is §9. Lengths cm, pressure mmHg (converted to dyn/cm^2 inside).
name: bicuspid_1.2d
N: 384                       # N = 3 * 2^7 as in the paper; --N overrides (multiple of 12)
n_leaflets: 2
geometry:
  radius_cm: 1.25            # r (d = 2.5 cm), constant from annulus to commissures
  commissure_height_over_r: 0.9   # h1 = 0.9 r, annulus height at the commissures
  commissure_tip_over_r: 0.5      # hc = 0.5 r, tip above h1 (h_total = 1.4 r)
pressure_mmHg: 60            # design (closed, diastolic) load; p_0 = -60 mmHg in the equations
tension:
  pressure_tension_ratio: 0.00477
  alpha: 1.6                 # circumferential, x tension_base
  beta: 0.055                # radial, x tension_base
  dec_tension_coeff_base: 20
  c_circ_dec: 2.28
  c_rad_dec: 1.17
  c_circ_dec_annulus: 1.8
reference:
  strain_circ: 0.15
  strain_rad: 0.54
  b_circ: 57.456509400487398
  b_rad: 22.397200094241359
free_edge:
  # no a_min_cm clamp in this (earlier) commit
  respacing_iterations: 2000
  respacing_tol: 1.0e-10
solver:
  method: ceres              # loaded solve: ceres (Levenberg-Marquardt, CHOLMOD) | newton (§2.4)
  relaxed_method: newton     # zero-pressure relaxation: newton | ceres (valvegen/README.md)
  linear_solver: sparselu    # sparselu (Eigen::SparseLU, least CPU time measured) | umfpack
  tol_dyn: 1.0e-3
