# valvemetrics: fsi-spec.md §5 metrics of one run (lengths cm, areas cm^2, pressures mmHg,
# volumes ml, times s of simulated time)
program: heartvalve 0.1.0+9ddee49dae45-dirty
run_dir: out/runs/bicuspid_1.57d-coarse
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
  orifice_area_cm2: 3.196783841
  mean_gradient_mmHg: 13.96373311
  peak_gradient_mmHg: 15.25826341
  stroke_volume_ml: 69.8331404
  net_flow_cycle_ml: 65.33663012
  regurgitant_volume_ml: 4.496510274
  regurgitant_fraction: 0.06438934649
  frame_time_s: 1.48
  frame_target_time_s: 1.484166
  frame_file: out/runs/bicuspid_1.57d-coarse/lagrangian/aortic_no_partition_192_074000.vtp
  orifice_boundary_points: 488
  orifice_boundary_loops: 1
  orifice_alpha_per_cm2: 0.0003783907982
  mean_gradient_window_s: [1.43, 1.53]
  mean_gradient_frames: 11
  peak_gradient_window_s: [0.8, 1.59]
  peak_gradient_frames: 80
  peak_gradient_time_s: 1.44
  lvot_slice_area_cm2: 5.33
  stj_slice_area_cm2: 7.77
  lvot_plane: {origin_cm: [7.0999999, 2.4, 3.7999999], normal: [-1, 0, 0]}
  stj_plane: {origin_cm: [4.4999999, 2.4, 3.7999999], normal: [-1, 0, 0]}
  stroke_window_s: [1.25002, 1.57652]
  ejection_end_found: true
  cycle_window_s: [0.8, 1.6]
regurgitation:
  closing_volume_ml: 4.135553637
  closing_volume_percent_of_forward: 5.922050209
  leakage_volume_ml: 0.2513484683
  leakage_volume_percent_of_forward: 0.359927202
  forward_volume_ml: 69.8331404
  peak_backflow_ml_per_s: -312.572406
  valve_closed: true
  closing_window_s: [0.7759, 0.79886]
  leakage_window_s: [0.79886, 1.25]
  closed_below_ml_per_s: 5
diastole:
  frame_time_s: 1.29
  frame_target_time_s: 1.28805
  frame_file: out/runs/bicuspid_1.57d-coarse/lagrangian/aortic_no_partition_192_064500.vtp
  leaflet_1:
    geometric_height_cm: 1.978428193
    gh_over_r: 1.582742555
    billow_cm: -0.1650875892
    effective_height_cm: 0.4401299888
    effective_height_min_cm: 0.605217578
    eh_over_gh: 0.2224644747
    ehmin_over_gh: 0.3059082862
    free_edge_length_cm: 4.012253899
    f_over_d: 1.60490156
  leaflet_2:
    geometric_height_cm: 2.074062482
    gh_over_r: 1.659249986
    billow_cm: -0.1640850945
    effective_height_cm: 0.4604197736
    effective_height_min_cm: 0.624504868
    eh_over_gh: 0.2219893458
    ehmin_over_gh: 0.3011022442
    free_edge_length_cm: 4.0170891
    f_over_d: 1.60683564
gradient_series:
  t_s: [0.8, 0.81, 0.82, 0.83, 0.84, 0.85, 0.86, 0.87, 0.88, 0.89, 0.9, 0.91, 0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99, 1, 1.01, 1.02, 1.03, 1.04, 1.05, 1.06, 1.07, 1.08, 1.09, 1.1, 1.11, 1.12, 1.13, 1.14, 1.15, 1.16, 1.17, 1.18, 1.19, 1.2, 1.21, 1.22, 1.23, 1.24, 1.25, 1.26, 1.27, 1.28, 1.29, 1.3, 1.31, 1.32, 1.33, 1.34, 1.35, 1.36, 1.37, 1.38, 1.39, 1.4, 1.41, 1.42, 1.43, 1.44, 1.45, 1.46, 1.47, 1.48, 1.49, 1.5, 1.51, 1.52, 1.53, 1.54, 1.55, 1.56, 1.57, 1.58, 1.59]
  dp_mmHg: [-179.8316254, -48.86775484, -62.43862679, -126.3914652, -100.2540047, -83.34045012, -91.31178232, -96.46334784, -91.0616037, -88.45066397, -90.20397032, -90.24910193, -88.35569307, -87.90000987, -87.84701266, -87.20069668, -86.47247623, -85.99096949, -85.52765014, -84.93869554, -84.36659796, -83.89236691, -83.36153534, -82.80520802, -82.28185161, -81.76754267, -81.2352846, -80.71405761, -80.20484641, -79.69660696, -79.18494575, -78.6714239, -78.15751547, -77.64883136, -77.13919776, -76.6315602, -76.12546501, -75.61465505, -75.07029766, -74.46449754, -73.77545249, -72.98961945, -72.11604987, -71.17852156, -70.20829405, -69.22818289, -68.2499302, -67.27298432, -66.29788097, -65.30692623, -63.938924, -61.15231795, -55.83075212, -46.92780205, -34.29725884, -19.09507113, -4.581225738, 4.462683735, 10.38848512, 11.58000014, 13.43381307, 13.75887284, 13.69686262, 15.24041214, 15.25826341, 14.78191078, 14.47757839, 14.57958554, 14.79581323, 14.10390349, 13.58310462, 13.01544552, 12.59705878, 11.16798829, 8.635329111, 5.860827348, 1.064295607, -4.699215447, -10.47286389, -18.30126695]
