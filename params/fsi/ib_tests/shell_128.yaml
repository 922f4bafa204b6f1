# Shell benchmark (shared/bench/README.md) at 128^3: an ellipsoidal elastic shell (icosphere
# level 6, 40,962 vertices, linear springs kappa = 0.1, two pole targets kappa = 1) relaxing
# toward the sphere of radius 0.25 in a periodic unit box; rho = 1, mu = 0.01, IB_4,
# dt = 0.1 h fixed, so nu dt/h^2 = 0.128 > 1/12: Crank-Nicolson viscosity. Expect a damped
# oscillation of the maximum velocity.
#
# Structure files: /usr/bin/python3 /work/shared/bench/gen_shell.py shell 6   (in the run dir)
# Run:             fsirun_ib_shell params/fsi/ib_tests/shell_64.yaml <run dir>
grid:
  cells: [128, 128, 128]
  lo_cm: [0.0, 0.0, 0.0]
  h_cm: 0.0078125
  periodic: true  # all three axes (the only box this runner supports)
fluid:
  rho: 1.0        # g/cm^3
  mu: 0.01        # P
  viscous: crank_nicolson  # nu dt / h^2 = 0.128 here, above the explicit limit 1/12
time:
  dt_s: 0.00078125 # 0.1 h
  steps: 200
  report_every: 10
structures:
  - name: shell
    dir: .
    kernel: IB_4
