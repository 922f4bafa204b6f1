# Hagen-Poiseuille pipe of radius 0.1 cm held by implicit Brinkman damping outside r = R.
box: {lo_cm: [0, -0.125, -0.125], cells: [4, 32, 32], h_cm: 0.0078125}
faces:
  x_lo: {kind: traction, pressure_dyn_per_cm2: 1.0}
  x_hi: {kind: traction, pressure_dyn_per_cm2: 0.0}
damping:
  outside_cylinder: {axis: 0, centre_cm: [0, 0, 0], radius_cm: 0.1}
  kappa_factor: 0.25
time: {dt_s: 1.2e-4, end_time_s: 0.6, output_every_steps: 1000}
