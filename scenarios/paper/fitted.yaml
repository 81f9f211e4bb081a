# Written by vfsim 0.1.0 calibrate from calibration.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/calibration.yaml -j 2 --write
objective: 0.218032390137664
evaluations: 35
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 132.34630687189858
    velocity_scale_error: 4.641774111177266e-05
experiments:
  translational:
    hand:
      effort:
        bias_N: 2
  pivot:
    hand:
      effort:
        bias_N: 1
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 4.210690499352301
    sim_std: 0.050564387587955076
    ratio: 0.6519913442371407
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.32835065616858444
    sim_std: 0.007579686038037234
    ratio: 1.0786815248639436
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.1998488724543055
    sim_std: 0.25858810402945137
    ratio: 1.0075725399755353
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.963932733350691
    sim_std: 0.17803077632814263
    ratio: 1.1866648249792573
    completed: true
checks:
  []
