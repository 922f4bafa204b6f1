# The opening lies outside the +x face: no boundary cell centre inside it.
box: {lo_cm: [0, 0, 0], cells: [8, 8, 8], h_cm: 0.1}
faces:
  x_hi:
    kind: mixed
    openings:
      - {name: nowhere, pressure_mmHg: 1, circle: {centre_cm: [5, 5], radius_cm: 0.1}}
time: {dt_s: 1.0e-3, steps: 2}
