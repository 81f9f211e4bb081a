# Written by vfsim 0.1.0 calibrate from crosscheck_table2.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 --write
objective: 0.024194110087097428
evaluations: 22
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 128.73008722497508
    velocity_scale_error: 0.0011674401885304886
  hand:
    effort:
      bias_fraction: 0.3070896190944755
experiments:
  translational:
    {}
residuals:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.3457589565647776
    sim_std: 0.23975539452698544
    ratio: 1.053516895448321
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.8919116814809014
    sim_std: 0.1765760702565235
    ratio: 1.1578298760783525
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 2.581904705128411
    sim_std: 0.025840530260138123
    ratio: 0.3997870467202024
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.27349606083010375
    sim_std: 0.009428200159707531
    ratio: 0.8984758897178178
    completed: true
