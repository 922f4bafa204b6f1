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
  # generated valves reach 2.3-2.5 cm, so the STJ slice cuts the leaflets' tips. Measured on the
  # demo run (side_of_mesh mask): mean 7.33 mmHg on the STJ plane (the reference's definition,
  # kept here), 12.46 mmHg with the plane 1 cm downstream (stj_offset_cm: 1.0). With the
  # flood-fill mask, whose shrunk lumen held a leaflet against the wall, the STJ plane gave
  # -2.30 mmHg (sinus pressure spikes) and +1 cm gave 47.3.
  stj_offset_cm: 0
frames:
  systole_s: 0.684166          # reference 1.484166 - 0.8
  diastole_s: 0.48805          # reference 1.28805 - 0.8
