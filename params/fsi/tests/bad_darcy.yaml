box: {lo_cm: [0, 0, 0], cells: [8, 8, 8], h_cm: 0.1}
faces: {}
time: {dt_s: 1.0e-3, steps: 2}
fluid:
  darcy_kappa_dt_min: 5        # below 10: the Darcy balance is for strong damping only
