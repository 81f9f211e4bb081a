# Written by vfsim 0.2.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.9363300985487086
evaluations: 43
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 49.90431111756756
  hand:
    effort:
      bias_N: 7.084918473431669
experiments:
  translational:
    {}
  pivot:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 49.90431111756756
    min: 1
    max: 50
    at_bound: max
    moves_targets_by: 0.0007817589379454858
  - key: hand.effort.bias_N
    experiment: ""
    value: 7.084918473431669
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 3.4296608366545787
    sim_std: 0.01326047502075973
    ratio: 0.531055222299492
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.6329006391921381
    sim_std: 0.004945324444157692
    ratio: 2.0791742417612946
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 5.555634657523021
    sim_std: 0.04974156604521086
    ratio: 1.7493654063615534
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.612597606024013
    sim_std: 0.04489973395486965
    ratio: 1.046001363664176
    completed: true
