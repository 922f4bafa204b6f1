# valvemetrics: the reference's metric windows (fsi-spec.md §5), all times in s of simulated
# time. These are also the built-in defaults (a test checks that the two agree).
time_base: absolute        # absolute | cycle (times below given for reference_cycle_s, scaled to the run's cycle_s)
reference_cycle_s: 0.8
flow:                      # §5.1: stroke volume from the OUTLET flux
  column: Q_outlet_ml_per_s
  cycle_start_s: 0.8       # net flow over (0.8, 1.6]
  cycle_end_s: 1.6
  systole_start_s: 1.25    # i0 = first sample with t > 1.25 s
  systole_search_from_s: 1.5   # end = last Q>0 -> Q<0 crossing after 1.5 s
  no_crossing: error           # error (reference) | window_end: integrate to the cycle window end
  closure_lookback_s: 0.1     # closing/leakage split (ISO 5840): the diastole searched from
                              # this long before cycle_start to systole_start
  closed_below_ml_per_s: 5    # the valve is closed once the backflow is under this
gradient:                  # §5.2: LVOT minus STJ lumen-slice mean pressure
  mean_window_s: [1.42, 1.52]  # first frame after 1.42 to first frame after 1.52, inclusive
  peak_window_s: [0.8, 1.6]
  drop_last_frame: true        # the reference never reads the final dump
  slice_spacing_h: 0.25        # plane sampling lattice spacing / h
  lumen_rule: any              # keep a cell-centre hexahedron with any lumen node (reference)
  pressure_array: p
  lumen_array: lumen
  # lvot_plane: {origin: [x, y, z], normal: [nx, ny, nz]}   # overrides run_info.yaml vessel.lvot_plane
  # stj_plane:  {origin: [x, y, z], normal: [nx, ny, nz]}
  stj_offset_cm: 0             # move the STJ plane along its normal (0: as the vessel gives it)
frames:                    # nearest output frame to these times (§5)
  systole_s: 1.484166
  diastole_s: 1.28805
