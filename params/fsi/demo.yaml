# Aortic case, demo workload (performance.md): 32 x 32 x 64 cells, h = 2 mm, one whole
# cycle (0.8 s; systole at the end of the cycle, t in ~[0.5, 0.8] s, so the valve opens),
# measured 311 s on 1 thread of the shared 2-core host (19.4 ms/step, 16000 steps; 8,922
# markers: valve + scaffold N = 96; the wall is the damped outside mask): the valve is closed
# in diastole (mean Q_valve +0.14 ml/s at a mean 78 mmHg back-pressure over [0.3, 0.5) s) and
# opens in systole (peak Q_valve 153 ml/s at 0.688 s, forward volume 26.5 ml). A straight vessel in a narrow box: inlet opening on the -z face,
# outlet opening on the +z face, the other faces as the reference's (lower faces zero
# traction, upper faces walls), everything outside the vessel damped (§2.5).
#
#   aortagen params/vessels/idealized_straight.yaml -o out/vessels/idealized_straight
#   valvegen params/valves/bicuspid_1.57d.yaml --N 96 -o out/valves/bicuspid_1.57d_N96
#   fsirun params/fsi/demo.yaml -o out/runs/demo            # --resume continues a stopped run
#
# Sections `box`, `faces`, `fluid`, `time` follow fsirun/run/run_config.h (the faces' openings are
# replaced by the vessel's rings, fsirun/aortic/aortic_case.h); `structures` the IB method
# (fsirun/ib/ib_method.h: the valve mount of `valve:` is the transform of every structure
# without its own); `lagrangian_every_steps`, `checkpoint`, `guards` fsirun/run/run_file.h;
# `circulation`, `vessel`, `valve` fsirun/aortic/ (every key validated, unknown keys are
# errors naming file:line:col and key).

box:                               # fsirun/run/run_config.h
  lo_cm: [0.0, 0.0, 0.0]
  cells: [32, 32, 64]
  h_cm: 0.2

faces:                             # fsi-spec.md §2.1; the openings are the vessel's rings
  x_lo: {kind: traction, pressure_mmHg: 0}   # open, zero traction (reference)
  x_hi: {kind: velocity, normal_velocity_cm_per_s: 0}
  y_lo: {kind: traction, pressure_mmHg: 0}   # open, zero traction (reference)
  y_hi: {kind: velocity, normal_velocity_cm_per_s: 0}
  z_lo:
    kind: mixed                    # traction inside the ring, wall elsewhere
    openings:
      - name: inlet
        pressure_mmHg: 0           # set every step to P_LV(t_n) by the aortic case
        ring_file: ../../out/vessels/idealized_straight/aorta_inlet.vertex
  z_hi:
    kind: mixed
    openings:
      - name: outlet
        pressure_mmHg: 0           # set every step to P_Ao (Windkessel) by the aortic case
        ring_file: ../../out/vessels/idealized_straight/aorta_outlet.vertex

fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.04, convection: upwind_biased3, damped_momentum: darcy}
# damped_momentum: darcy (default) | whole. darcy: H = -rho N + mu L u is dropped deep inside the
# damped outside of the vessel (kappa dt / rho >= darcy_kappa_dt_min: 100, darcy_margin_cells: 3
# from any other DOF; fsirun/fluid/darcy_region.h): a whole demo cycle's metrics within 2.4e-8 of whole.

time:
  dt_s: 5.0e-5                  # 1e-4 trips the CFL guard at step 4 with the N = 96 valve (measured)
  end_time_s: 0.8               # one whole cycle
  output_every_steps: 100       # fields.vti

lagrangian_every_steps: 400       # lagrangian/<structure>_NNNNNN.vtp

checkpoint:
  interval_steps: 1000             # plus on SIGINT/SIGTERM; <run>/checkpoints/
  keep: 3

guards:
  cfl_max: 0.5                     # stop (exit 4) when u dt/h exceeds this

structures:                        # the IB method's list (fsirun/ib/ib_method.h)
  - name: aortic_no_partition_96   # the manifest's `name:` (valvegen names it by N); its transform comes from `valve:`
                                   # below (fsirun/aortic/valve_mount.h)
    dir: ../../out/valves/bicuspid_1.57d_N96
    manifest: ../../out/valves/bicuspid_1.57d_N96/valve.yaml
    kernel: IB_5
  - name: aortic_no_partition_96_scaffold
    dir: ../../out/valves/bicuspid_1.57d_N96
    kernel: IB_5
    hold: markers                  # | damping (no markers; measured in params/fsi/coarse.yaml)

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
  manifest: ../../out/vessels/idealized_straight/vessel.yaml   # written by aortagen
  mask: side_of_mesh               # CGAL side-of-mesh on the capped surface (lumen = the surface's
                                   # volume to 1 %). The reference's flood fill shrinks the lumen by
                                   # ~1-2 cells (coarse: 3.93 of 4.91 cm^2 at the annulus): with the
                                   # damping wall the leaflets' base then sits in the frozen zone, and
                                   # in the demo leaflet 2 stuck open against it (diastolic back flow
                                   # -72 ml/s at 64 mmHg; side_of_mesh: +0.4 ml/s at 82 mmHg).
  damp_outside: true               # F = -kappa u outside the vessel
  wall: damping                    # damping | targets (layered target points, the reference).
                                   # damping: the outside mask at outside_kappa_factor (default
                                   # 1000) x 0.25 rho/dt is the wall (Darcy, leak ~ 1/kappa;
                                   # fsirun/fluid/viscous.h). Measured over t < 0.05 s: Q_inlet,
                                   # Q_valve, Q_outlet agree to < 1 ml/s at 14.8 ms/step; the
                                   # 3-layer target wall (43 k more markers) let 75 ml/s leave
                                   # through the zero-traction faces at 64.7 ms/step.
  targets:                         # used when wall: targets
    layers: 3
    layer_spacing_cm: 0.1          # h/2
    kappa_dyn_per_cm: 116459.09    # 2 x 58229.54577 per point (fsi-spec.md §3.3)
    eta_dyn_s_per_cm: 0

valve:                             # fsirun/aortic/valve_mount.h
  dir: ../../out/valves/bicuspid_1.57d_N96
  manifest: valve.yaml             # relative to dir
  rotation_deg: 0                  # turn about the annulus axis (commissure orientation)
  # frame: {centre_cm: [..], normal: [..], reference: [..]}  # default: the vessel's annulus frame
