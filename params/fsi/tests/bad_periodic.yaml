box: {lo_cm: [0, 0, 0], cells: [8, 8, 8], h_cm: 0.1}
faces:
  x_lo: {kind: periodic}
time: {dt_s: 1.0e-3, steps: 2}
