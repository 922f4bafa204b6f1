# A box with one circular opening at 2 dyn/cm^2 in the +x wall and the -x face open at 0.
box: {lo_cm: [0, 0, 0], cells: [32, 16, 16], extents_cm: [1.0, 0.5, 0.5]}
faces:
  x_lo: {kind: traction, pressure_mmHg: 0}
  x_hi:
    kind: mixed
    openings:
      - name: inlet
        pressure_dyn_per_cm2: 2.0
        circle: {centre_cm: [0.25, 0.25], radius_cm: 0.15, vertices: 64}
time: {dt_s: 2.0e-3, steps: 200, output_every_steps: 50}
