# Pressure-driven plane channel: walls on y (H = 0.2 cm), traction faces on x (dp = 1 dyn/cm^2
# over L = 0.05 cm), periodic z. Steady flux per width: H^3 dp / (12 mu L) = 0.3333 ml/s/cm;
# on this MAC grid the steady value is larger by 2 (h/H)^2 = 0.78 % (tests/fsirun_fluid/poiseuille_test.cc).
box: {lo_cm: [0, 0, 0], cells: [4, 16, 2], h_cm: 0.0125}
faces:
  x_lo: {kind: traction, pressure_dyn_per_cm2: 1.0}
  x_hi: {kind: traction, pressure_dyn_per_cm2: 0.0}
  y_lo: {kind: velocity}
  y_hi: {kind: velocity}
  z_lo: {kind: periodic}
  z_hi: {kind: periodic}
fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.04}
time: {dt_s: 3.0e-4, end_time_s: 1.5, output_every_steps: 1000}
