# Written by vfsim 0.2.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.039544057668856464
evaluations: 53
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 50
  hand:
    effort:
      bias_N: 4.155754254125607
experiments:
  pivot:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 50
    min: 1
    max: 50
    at_bound: max
    moves_targets_by: 0.002208179963254365
  - key: hand.effort.bias_N
    experiment: ""
    value: 4.155754254125607
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 5.724556524509896
    sim_std: 0.014289697109835145
    ratio: 0.8864012456272484
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.356547177992061
    sim_std: 0.0013542159819726915
    ratio: 1.1713113600264815
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.337355121505584
    sim_std: 0.01941054161196323
    ratio: 1.0508706850260041
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 4.918259291243268
    sim_std: 0.08605472668936262
    ratio: 1.9691153025756767
    completed: true
