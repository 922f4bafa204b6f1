box: {lo_cm: [0, 0, 0], cells: [8, 8, 8], h_cm: 0.01}
faces: {}
time: {dt_s: 1.0, steps: 2}
