# valvemetrics: fsi-spec.md §5 metrics of one run (lengths cm, areas cm^2, pressures mmHg,
# volumes ml, times s of simulated time)
program: heartvalve 0.1.0+ecab9c1f81d7-dirty
run_dir: out/runs/bicuspid_1.8d-coarse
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
  orifice_area_cm2: 3.579831509
  mean_gradient_mmHg: 11.23365457
  peak_gradient_mmHg: 21.20517746
  stroke_volume_ml: 73.63046727
  net_flow_cycle_ml: 66.81367238
  regurgitant_volume_ml: 6.816794881
  regurgitant_fraction: 0.09258117101
  frame_time_s: 1.48
  frame_target_time_s: 1.484166
  frame_file: out/runs/bicuspid_1.8d-coarse/lagrangian/aortic_no_partition_192_074000.vtp
  orifice_boundary_points: 335
  orifice_boundary_loops: 1
  orifice_alpha_per_cm2: 0.0007604561271
  mean_gradient_window_s: [1.43, 1.53]
  mean_gradient_frames: 11
  peak_gradient_window_s: [0.8, 1.59]
  peak_gradient_frames: 80
  peak_gradient_time_s: 1.4
  lvot_slice_area_cm2: 5.33
  stj_slice_area_cm2: 7.77
  lvot_plane: {origin_cm: [7.0999999, 2.4, 3.7999999], normal: [-1, 0, 0]}
  stj_plane: {origin_cm: [4.4999999, 2.4, 3.7999999], normal: [-1, 0, 0]}
  stroke_window_s: [1.25002, 1.57698]
  ejection_end_found: true
  cycle_window_s: [0.8, 1.6]
regurgitation:
  closing_volume_ml: 6.827274895
  closing_volume_percent_of_forward: 9.272350357
  leakage_volume_ml: 0.4531113385
  leakage_volume_percent_of_forward: 0.6153856621
  forward_volume_ml: 73.63046727
  peak_backflow_ml_per_s: -365.7891135
  valve_closed: true
  closing_window_s: [0.77616, 0.80754]
  leakage_window_s: [0.80754, 1.25]
  closed_below_ml_per_s: 5
diastole:
  frame_time_s: 1.29
  frame_target_time_s: 1.28805
  frame_file: out/runs/bicuspid_1.8d-coarse/lagrangian/aortic_no_partition_192_064500.vtp
  leaflet_1:
    geometric_height_cm: 2.242267264
    gh_over_r: 1.793813811
    billow_cm: -0.4344215507
    effective_height_cm: 0.1659020895
    effective_height_min_cm: 0.6003236402
    eh_over_gh: 0.0739885437
    ehmin_over_gh: 0.2677306357
    free_edge_length_cm: 4.871264649
    f_over_d: 1.94850586
  leaflet_2:
    geometric_height_cm: 2.247075187
    gh_over_r: 1.79766015
    billow_cm: -0.4712526785
    effective_height_cm: -0.02303609633
    effective_height_min_cm: 0.4482165822
    eh_over_gh: -0.01025159125
    ehmin_over_gh: 0.1994666599
    free_edge_length_cm: 5.02396527
    f_over_d: 2.009586108
gradient_series:
  t_s: [0.8, 0.81, 0.82, 0.83, 0.84, 0.85, 0.86, 0.87, 0.88, 0.89, 0.9, 0.91, 0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99, 1, 1.01, 1.02, 1.03, 1.04, 1.05, 1.06, 1.07, 1.08, 1.09, 1.1, 1.11, 1.12, 1.13, 1.14, 1.15, 1.16, 1.17, 1.18, 1.19, 1.2, 1.21, 1.22, 1.23, 1.24, 1.25, 1.26, 1.27, 1.28, 1.29, 1.3, 1.31, 1.32, 1.33, 1.34, 1.35, 1.36, 1.37, 1.38, 1.39, 1.4, 1.41, 1.42, 1.43, 1.44, 1.45, 1.46, 1.47, 1.48, 1.49, 1.5, 1.51, 1.52, 1.53, 1.54, 1.55, 1.56, 1.57, 1.58, 1.59]
  dp_mmHg: [-55.49352792, -99.5060183, -90.27872925, -84.16728843, -102.6653681, -87.0556985, -93.2905691, -89.73040632, -88.4637659, -89.47229298, -87.4802719, -87.73997185, -86.72826248, -86.27184413, -85.71544494, -85.14318088, -84.57942815, -84.05810792, -83.50703983, -82.96825251, -82.43166331, -81.89083418, -81.32120437, -80.82246873, -80.25578619, -79.76172091, -79.22294314, -78.70754876, -78.18863155, -77.67821773, -77.1744264, -76.67481124, -76.18059976, -75.69035676, -75.20357374, -74.72068728, -74.24295466, -73.75567104, -73.23652284, -72.65770794, -71.99514483, -71.23974419, -70.39976897, -69.49879438, -68.56593351, -67.62480465, -66.68529334, -65.74583601, -64.80574503, -63.84957488, -62.55417304, -59.89194118, -54.80140265, -46.22341908, -33.97661258, -19.09566957, -4.665299901, 5.657854779, 10.90033772, 18.17090033, 21.20517746, 11.62167048, 11.73505273, 12.16349953, 12.21845737, 12.52381147, 11.96974754, 12.07134598, 11.86451495, 11.52408444, 11.27458625, 10.04849221, 9.673102493, 8.238558031, 6.232474402, 3.243065275, -0.7175631945, -5.326387984, -11.0061297, -18.27949534]
