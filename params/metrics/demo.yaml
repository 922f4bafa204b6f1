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
gradient:
  mean_window_s: [0.62, 0.72]  # reference (1.42, 1.52] - 0.8
  peak_window_s: [0.0, 0.8]
  # The idealized vessels put the STJ 1.9 cm above the annulus, but the open leaflets of the
  # generated valves reach 2.3-2.5 cm: the STJ slice then cuts the leaflets and the sinus
  # behind them, where the pressure at h = 2 mm is hundreds of mmHg above the jet's (measured:
  # lumen-mean 116 vs 81 mmHg on the axis at t = 0.68 s), and the mean gradient came out
  # -2.3 mmHg while P_LV - P_Ao was ~40 mmHg. One cm downstream (above the leaflet tips) the
  # slice sees the jet: mean gradient 47.3 mmHg, consistent with the 3.5 m/s jet (4 v^2 = 48).
  stj_offset_cm: 1.0
frames:
  systole_s: 0.684166          # reference 1.484166 - 0.8
  diastole_s: 0.48805          # reference 1.28805 - 0.8
