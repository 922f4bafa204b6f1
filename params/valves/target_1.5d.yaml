# True-bicuspid aortic valve designed to targets (issue 8): free-edge rest length 1.5d = 3.75 cm
# (d = 2.5 cm) and radial rest height 1.7 cm at the leaflet centre, the values of the paper's
# 1.5d case (valvegen-spec.md §10 titles; the paper tuned the coefficients by hand). The tension
# coefficients are the starting point of the outer solve (those of bicuspid_1.5d.yaml); the solve
# replaces c_circ_dec and c_rad_dec, c_circ_dec_annulus stays. Everything else as bicuspid_1.5d.yaml.
name: target_1.5d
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
  c_circ_dec: 2.8
  c_rad_dec: 1.28
  c_circ_dec_annulus: 1.8
reference:
  strain_circ: 0.15
  strain_rad: 0.54
  b_circ: 57.456509400487398
  b_rad: 22.397200094241359
free_edge:
  a_min_cm: 0.1             # clamp of the sin^2 free-edge offset (commits 40405e1 on)
  respacing_iterations: 2000
  respacing_tol: 1.0e-10
solver:
  method: ceres              # loaded solve: ceres (Levenberg-Marquardt, CHOLMOD) | newton (§2.4)
  relaxed_method: newton     # zero-pressure relaxation: newton | ceres (valvegen/README.md)
  linear_solver: umfpack     # umfpack | sparselu (Eigen::SparseLU)
  tol_dyn: 1.0e-3
targets:
  free_edge_rest_length: 1.5d    # one leaflet, rest (§7); or free_edge_rest_length_cm
  radial_rest_height_cm: 1.7
  free:                            # coefficients varied, with bounds
    c_circ_dec: [0.5, 6.0]
    c_rad_dec: [0.5, 6.0]
  tolerance_cm: 0.005
  max_iterations: 30
