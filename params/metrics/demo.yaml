# valvemetrics for the demo run (params/fsi/demo.yaml): ONE cycle of 0.8 s (the reference
# metrics use cycle 2, t in [0.8, 1.6] s). The windows are the reference's cycle-2 windows moved
# back by one cycle (fsi-spec.md §5): systole is at the end of the cycle. A first cycle still
# carries the start-up (the Windkessel ramp to 0.2 s), so the numbers show the pipeline end to
# end on a coarse 2 mm grid and are not comparable with the paper's. Keys as in default.yaml.
time_base: absolute
flow:
  cycle_start_s: 0.0
  cycle_end_s: 0.8
  systole_start_s: 0.45        # reference 1.25 - 0.8
  systole_search_from_s: 0.7   # reference 1.5 - 0.8
  no_crossing: window_end      # the run ends at 0.8 s, possibly before the valve closes
  closure_lookback_s: 0.1     # closing/leakage split (ISO 5840): the diastole searched from
                              # this long before cycle_start to systole_start
  closed_below_ml_per_s: 5    # the valve is closed once the backflow is under this
gradient:
  mean_window_s: [0.62, 0.72]  # reference (1.42, 1.52] - 0.8
  peak_window_s: [0.0, 0.8]
  # The STJ plane is the vessel's (2.1 cm above the annulus in params/vessels/); the open
  # leaflets of the longest valves reach 2.6 cm, so on their runs it cuts the leaflets' tips.
  stj_offset_cm: 0
frames:
  systole_s: 0.684166          # reference 1.484166 - 0.8
  diastole_s: 0.48805          # reference 1.28805 - 0.8
