# Decaying Taylor-Green vortex in a periodic box of side 2 pi (2-D in x-y).
box: {lo_cm: [0, 0, 0], cells: [32, 32, 2], h_cm: 0.19634954084936207}
faces:
  x_lo: {kind: periodic}
  x_hi: {kind: periodic}
  y_lo: {kind: periodic}
  y_hi: {kind: periodic}
  z_lo: {kind: periodic}
  z_hi: {kind: periodic}
initial: {kind: taylor_green, amplitude_cm_per_s: 1.0}
time: {dt_s: 0.02, end_time_s: 1.0, output_every_steps: 10}
