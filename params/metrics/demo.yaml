# valvemetrics for the demo run (params/fsi/demo.yaml): 0.25 s of simulated time, the start-up
# of the first cycle, frames every 5 ms. The reference's cycle-2 windows do not exist in such a
# run, so the windows below are placed inside it; the numbers show the pipeline end to end and
# are not comparable with the paper's. Keys as in default.yaml.
time_base: absolute
flow:
  cycle_start_s: 0.0
  cycle_end_s: 0.25
  systole_start_s: 0.0
  systole_search_from_s: 0.1
  no_crossing: window_end      # a start-up run need not close the valve
gradient:
  mean_window_s: [0.15, 0.24]
  peak_window_s: [0.0, 0.25]
frames:
  systole_s: 0.2
  diastole_s: 0.1
