# Aortic case, coarse workload (performance.md): 96 x 48 x 128 cells, h = 1 mm, dt = 2e-5 s,
# two cycles of 0.8 s (80,000 steps). The box is the reference's shape (fsi-spec.md §1):
# inlet (LVOT) opening on the +x face, outlet (ascending aorta) opening on the +z face, the
# lower faces zero traction, everything outside the vessel damped (§2.5).
#
#   aortagen params/vessels/idealized_bent.yaml -o out/vessels/idealized_bent
#   valvegen params/valves/bicuspid_1.57d.yaml --N 192 -o out/valves/bicuspid_1.57d_N192
#   fsirun params/fsi/coarse.yaml -o out/runs/coarse_1.57d
#
# Sections `box`, `faces`, `fluid`, `time` follow fsirun/run/run_config.h; `structures` the IB
# method (fsirun/ib/ib_method.h); `lagrangian_every_steps`, `checkpoint`, `guards`
# fsirun/run/run_file.h; `circulation`, `vessel`, `valve` fsirun/aortic/ (every key validated,
# unknown keys are errors naming file:line:col and key). Make target:
#   make fsi CASE=bicuspid_1.57d RES=coarse      (out/runs/bicuspid_1.57d-coarse)
# Fields and structures every 500 steps (0.01 s): 160 frames of ~23 MB for two cycles.

box:                               # fsirun/run/run_config.h
  lo_cm: [0.0, 0.0, 0.0]
  cells: [96, 48, 128]
  h_cm: 0.1

faces:                             # fsi-spec.md §2.1; the openings are the vessel's rings
  x_lo: {kind: traction, pressure_mmHg: 0}   # open, zero traction (reference)
  x_hi:
    kind: mixed                    # traction inside the ring, wall elsewhere
    openings:
      - name: inlet
        pressure_mmHg: 0           # set every step to P_LV(t_n) by the aortic case
        ring_file: ../../out/vessels/idealized_bent/aorta_inlet.vertex
  y_lo: {kind: traction, pressure_mmHg: 0}   # open, zero traction (reference)
  y_hi: {kind: velocity, normal_velocity_cm_per_s: 0}
  z_lo: {kind: traction, pressure_mmHg: 0}   # open, zero traction (reference)
  z_hi:
    kind: mixed
    openings:
      - name: outlet
        pressure_mmHg: 0           # set every step to P_Ao (Windkessel) by the aortic case
        ring_file: ../../out/vessels/idealized_bent/aorta_outlet.vertex

fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.04, convection: upwind_biased3, damped_momentum: darcy}
# damped_momentum: darcy (default) | whole. darcy: H = -rho N + mu L u is dropped deep inside the
# damped outside of the vessel (kappa dt / rho >= darcy_kappa_dt_min: 100, darcy_margin_cells: 3
# from any other DOF; fsirun/fluid/darcy_region.h): a whole demo cycle's metrics within 2.4e-8 of whole.

pressure_solver:
  fftw_planner: measure            # 38 vs 87 ns/cell-step for the pressure (measured); the plans
                                   # are kept in <run>/fftw.wisdom so --resume is bit-identical

time:
  dt_s: 2.0e-5
  end_time_s: 1.6               # two cycles of 0.8 s
  output_every_steps: 500      # fields.vti every 0.01 s (the reference: int(1/(dt*600)) = 83)

lagrangian_every_steps: 500      # lagrangian/<structure>_NNNNNN.vtp

checkpoint:
  interval_steps: 1000             # plus on SIGINT/SIGTERM; <run>/checkpoints/
  keep: 3

guards:
  cfl_max: 0.5                     # stop (exit 4) when u dt/h exceeds this

structures:                        # the IB method's list (fsirun/ib/ib_method.h)
  - name: aortic_no_partition_192   # the manifest's `name:` (valvegen names it by N); its transform comes from `valve:`
                                   # below (fsirun/aortic/valve_mount.h)
    dir: ../../out/valves/bicuspid_1.57d_N192
    manifest: ../../out/valves/bicuspid_1.57d_N192/valve.yaml
    kernel: IB_5
  - name: aortic_no_partition_192_scaffold
    dir: ../../out/valves/bicuspid_1.57d_N192
    kernel: IB_5
    hold: markers                  # markers (the reference: 16,464 target points) | damping: the
                                   # rigid scaffold held by the damping within hold_radius_h: 1.0
                                   # x h of its points, no markers. Measured, first cycle, one
                                   # thread each, side by side: 63.4 vs 52.0 ms/step; orifice
                                   # area 3.189 vs 3.202 cm^2, mean gradient 10.54 vs 10.81 mmHg,
                                   # SV 63.52 vs 63.95 ml, regurgitation 12.13 vs 12.64 ml, but
                                   # the closed leaflets' E_h 0.29/0.46 vs 0.34/0.26 cm.

circulation:                       # fsirun/aortic/circulation_params.h
  cycle_s: 0.8
  series_interval_steps: 1         # series.csv: one row per step, like the reference's bc_data
  lv_pressure:                     # P_LV(t) at the inlet, fsi-spec.md §2.2
    source: reference              # reference knots | knots (knots_t_s, knots_P_mmHg) | table (table_csv)
    sample_dt_s: 5.0e-6            # quadrature step of the Fourier coefficients
    smoothing_radius_s: 0.05       # cos^2 bump
    n_coefficients: 600            # the file's n; n - 1 = 599 harmonics used
    reference_lag: true            # the Matlab convolution's one-sample lag
  windkessel:                      # outlet RCR, fsi-spec.md §2.3 (cgs)
    R_p_cgs: 83.6698220729         # dyn s/cm^5
    C_cgs: 0.00167055364456        # cm^5/dyn
    R_d_cgs: 1287.64596307         # dyn s/cm^5
    P_wk0_mmHg: 94
    equal_pressure_until_s: 0.02   # P_Ao = P_LV before this
    rcr_on_time_s: 0.2             # linear ramp + (R_p + R_d) Q until this, then the RCR
    ramp_start_lv_time_s: 0.1      # ramp starts from P_LV(0.1 s)
    initial_equal_to_ventricle: true

vessel:                            # fsirun/aortic/vessel.h
  manifest: ../../out/vessels/idealized_bent/vessel.yaml   # written by aortagen
  mask: side_of_mesh               # CGAL side-of-mesh on the capped surface (lumen = the surface's
                                   # volume to 1 %). The reference's flood fill shrinks the lumen by
                                   # ~1-2 cells (coarse: 3.93 of 4.91 cm^2 at the annulus): with the
                                   # damping wall the leaflets' base then sits in the frozen zone, and
                                   # in the demo leaflet 2 stuck open against it (diastolic back flow
                                   # -72 ml/s at 64 mmHg; side_of_mesh: +0.4 ml/s at 82 mmHg).
  damp_outside: true               # F = -kappa u outside the vessel
  wall: damping                    # damping | targets (layered target points, the reference).
                                   # damping: the outside mask at outside_kappa_factor (default
                                   # 1000) x 0.25 rho/dt is the wall (Darcy: leak ~ 1/kappa,
                                   # fsirun/fluid/viscous.h); the target wall is 206 k markers here
                                   # (325 ms/step against 82 ms/step, measured on one thread).
  targets:                         # used when wall: targets
    layers: 3
    layer_spacing_cm: 0.05         # h/2
    kappa_dyn_per_cm: 116459.09    # 2 x 58229.54577 per point (fsi-spec.md §3.3)
    eta_dyn_s_per_cm: 0

valve:                             # fsirun/aortic/valve_mount.h
  dir: ../../out/valves/bicuspid_1.57d_N192
  manifest: valve.yaml             # relative to dir
  rotation_deg: 0                  # turn about the annulus axis (commissure orientation)
  # frame: {centre_cm: [..], normal: [..], reference: [..]}  # default: the vessel's annulus frame
