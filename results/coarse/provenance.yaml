# tools/sweep/collect_results.py: where each result came from
resolution: coarse
host:
  name: vm
  cpu: AMD EPYC
  cores: 2
cases:
  bicuspid_1.57d:
    fsirun: heartvalve 0.1.0+9ddee49dae45-dirty
    run_file: out/runs/bicuspid_1.57d-coarse.run.yaml
    resolved_config_sha256: ac002af46de015b2a1f36060e1e3b092040733e652ae7f689fe4694a4e17e7e7
    valve_parameter_file: /work/sweep/params/valves/bicuspid_1.57d.yaml
    valve_parameter_sha256: 860f0eb8dc873348d14a98499321a521fa71a606dd0073709cb942a1b457e3ec
    steps: 80000
    legs: 1
    wall_time_s: 4028.1
    steps_per_s: 19.86
  bicuspid_1.1d:
    fsirun: heartvalve 0.1.0+9ddee49dae45-dirty
    run_file: out/runs/bicuspid_1.1d-coarse.run.yaml
    resolved_config_sha256: 40986359f3240a7773d8e3b645f00e2d4c3b5147e394e3ec0efde3235804e3d2
    valve_parameter_file: /work/sweep/params/valves/bicuspid_1.1d.yaml
    valve_parameter_sha256: 9eceb4fca9639d0a0d48a0bd923957a607f02fac56bac2f50ee60a046c07f177
    steps: 80000
    legs: 1
    wall_time_s: 4341.8
    steps_per_s: 18.43
  bicuspid_1.8d:
    fsirun: heartvalve 0.1.0+aef6a0789df5
    run_file: out/runs/bicuspid_1.8d-coarse.run.yaml
    resolved_config_sha256: 8e34163c8d6ce093a482cf173d11c6f0b81ba49d39ec08074cb5e397a0e4d7b6
    valve_parameter_file: /work/main/params/valves/bicuspid_1.8d.yaml
    valve_parameter_sha256: 697bba5271d7a00dc928f4258e025d39c47a0e8dcc224b7c9147caf927f13e5d
    steps: 80000
    legs: 3
    wall_time_s: 7186.4
    steps_per_s: 11.13
    kept_from_earlier_collection: true
missing:
- bicuspid_1.3d
- bicuspid_1.4d
- bicuspid_1.7d
- bicuspid_1.2d
- bicuspid_1.5d
- bicuspid_less_bowl
- bicuspid_less_height
- bicuspid_less_bowl_height
