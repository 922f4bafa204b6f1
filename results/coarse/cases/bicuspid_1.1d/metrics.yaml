# valvemetrics: fsi-spec.md §5 metrics of one run (lengths cm, areas cm^2, pressures mmHg,
# volumes ml, times s of simulated time)
program: heartvalve 0.1.0+9ddee49dae45-dirty
run_dir: out/runs/bicuspid_1.1d-coarse
config: params/metrics/default.yaml
run:
  grid_n: [96, 48, 128]
  h_cm: 0.1
  dt_s: 2e-05
  cycle_s: 0.8
  cycles: 2
  output_interval_steps: 500
  time_scale: 1
valve:
  name: aortic_no_partition_192
  N: 192
  j_max: 192
  k_max: 33
  layers: 3
  n_leaflets: 2
  annulus_diameter_cm: 2.5
systole:
  orifice_area_cm2: 1.385342006
  mean_gradient_mmHg: 45.37653119
  peak_gradient_mmHg: 46.4062579
  stroke_volume_ml: 36.80723093
  net_flow_cycle_ml: 33.78402569
  regurgitant_volume_ml: 3.023205239
  regurgitant_fraction: 0.08213617712
  frame_time_s: 1.48
  frame_target_time_s: 1.484166
  frame_file: out/runs/bicuspid_1.1d-coarse/lagrangian/aortic_no_partition_192_074000.vtp
  orifice_boundary_points: 301
  orifice_boundary_loops: 1
  orifice_alpha_per_cm2: 0.002860805201
  mean_gradient_window_s: [1.43, 1.53]
  mean_gradient_frames: 11
  peak_gradient_window_s: [0.8, 1.59]
  peak_gradient_frames: 80
  peak_gradient_time_s: 1.51
  lvot_slice_area_cm2: 5.33
  stj_slice_area_cm2: 7.77
  lvot_plane: {origin_cm: [7.0999999, 2.4, 3.7999999], normal: [-1, 0, 0]}
  stj_plane: {origin_cm: [4.4999999, 2.4, 3.7999999], normal: [-1, 0, 0]}
  stroke_window_s: [1.25002, 1.57674]
  ejection_end_found: true
  cycle_window_s: [0.8, 1.6]
regurgitation:
  closing_volume_ml: 3.329154767
  closing_volume_percent_of_forward: 9.044838973
  leakage_volume_ml: 0.2140526745
  leakage_volume_percent_of_forward: 0.5815506059
  forward_volume_ml: 36.80723093
  peak_backflow_ml_per_s: -242.6769472
  valve_closed: true
  closing_window_s: [0.7734, 0.79852]
  leakage_window_s: [0.79852, 1.25]
  closed_below_ml_per_s: 5
diastole:
  frame_time_s: 1.29
  frame_target_time_s: 1.28805
  frame_file: out/runs/bicuspid_1.1d-coarse/lagrangian/aortic_no_partition_192_064500.vtp
  leaflet_1:
    geometric_height_cm: 2.155585176
    gh_over_r: 1.72446814
    billow_cm: -0.06929843846
    effective_height_cm: 1.104489325
    effective_height_min_cm: 1.173787764
    eh_over_gh: 0.5123849142
    ehmin_over_gh: 0.5445332326
    free_edge_length_cm: 2.982610774
    f_over_d: 1.19304431
  leaflet_2:
    geometric_height_cm: 2.136855809
    gh_over_r: 1.709484647
    billow_cm: -0.06927832288
    effective_height_cm: 1.095194694
    effective_height_min_cm: 1.164473017
    eh_over_gh: 0.5125262499
    ehmin_over_gh: 0.544946932
    free_edge_length_cm: 2.992721245
    f_over_d: 1.197088498
gradient_series:
  t_s: [0.8, 0.81, 0.82, 0.83, 0.84, 0.85, 0.86, 0.87, 0.88, 0.89, 0.9, 0.91, 0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99, 1, 1.01, 1.02, 1.03, 1.04, 1.05, 1.06, 1.07, 1.08, 1.09, 1.1, 1.11, 1.12, 1.13, 1.14, 1.15, 1.16, 1.17, 1.18, 1.19, 1.2, 1.21, 1.22, 1.23, 1.24, 1.25, 1.26, 1.27, 1.28, 1.29, 1.3, 1.31, 1.32, 1.33, 1.34, 1.35, 1.36, 1.37, 1.38, 1.39, 1.4, 1.41, 1.42, 1.43, 1.44, 1.45, 1.46, 1.47, 1.48, 1.49, 1.5, 1.51, 1.52, 1.53, 1.54, 1.55, 1.56, 1.57, 1.58, 1.59]
  dp_mmHg: [-128.150332, -44.9678686, -55.96921974, -113.3205244, -81.92309322, -71.37039487, -82.58171961, -83.9269602, -76.86490681, -76.97441659, -78.99962908, -77.38286286, -76.1802389, -76.49241945, -75.97227752, -75.17234403, -74.89069571, -74.41007129, -73.83775939, -73.4220212, -72.93598549, -72.42011493, -71.9826036, -71.50571588, -71.0255225, -70.57175978, -70.10147425, -69.6365229, -69.17411415, -68.71161371, -68.25202815, -67.79397918, -67.33253063, -66.87774366, -66.42499512, -65.97058205, -65.51852043, -65.05996759, -64.56808285, -64.01320422, -63.3720947, -62.63466507, -61.80841449, -60.91793456, -59.99509592, -59.06230202, -58.13065868, -57.20150554, -56.27318539, -55.32926535, -54.00998796, -51.30213237, -46.03466409, -37.25800921, -24.89031942, -10.52545998, 0.7199048136, 6.727892086, 11.96638266, 42.15009311, 43.24803001, 42.13827125, 42.765749, 43.88929914, 44.32733521, 44.77711275, 45.38168282, 45.1580797, 45.76956077, 46.36557119, 45.78561708, 46.4062579, 46.20298495, 45.07834152, 41.56219981, 34.73197732, 24.12082367, 10.94546919, -1.777173552, -8.954486505]
