# Written by vfsim 0.2.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.9165398058130826
evaluations: 56
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 50
  hand:
    effort:
      bias_N: 5.940033483035084
experiments:
  translational:
    {}
  pivot:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 50
    min: 1
    max: 50
    at_bound: max
    moves_targets_by: 0.0007120203171979428
  - key: hand.effort.bias_N
    experiment: ""
    value: 5.940033483035084
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 3.4172245122252667
    sim_std: 0.004470877221724773
    ratio: 0.5291295581160799
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.6223176942299453
    sim_std: 0.0016065335328327938
    ratio: 2.044407668298112
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 2.9980013876582827
    sim_std: 0.007960484389483836
    ratio: 0.9440145436294107
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.096711644047744
    sim_std: 0.0214672718953854
    ratio: 0.8394569580204765
    completed: true
