# Written by vfsim 0.1.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.14333496157147804
evaluations: 39
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 200
    velocity_scale_error: 0
  hand:
    effort:
      bias_fraction: 0.5
experiments:
  pivot:
    {}
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 4.480349115630467
    sim_std: 0.04041715430462696
    ratio: 0.6937457984624923
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.33579541458224016
    sim_std: 0.006304432882090832
    ratio: 1.1031386812819979
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 1.9620521272474687
    sim_std: 0.09213295039644377
    ratio: 0.6178135043917969
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.9256379355343993
    sim_std: 0.196860477604235
    ratio: 1.1713328003901187
    completed: true
