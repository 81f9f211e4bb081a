# Written by vfsim 0.2.0 calibrate from calibration.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/calibration.yaml -j 2 --write
objective: 0.9710741960456768
evaluations: 58
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 7.528231515958957
  hand:
    effort:
      bias_N: 6.445205279668934
experiments:
  translational:
    {}
  pivot:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 7.528231515958957
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: ""
    value: 6.445205279668934
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 3.2238704913938343
    sim_std: 0.01426243285415466
    ratio: 0.49919025291781527
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.6072050840840713
    sim_std: 0.005415855257039241
    ratio: 1.9947604601973432
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.3134837356571376
    sim_std: 0.02045769300129765
    ratio: 1.0433540322618355
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.756874518331707
    sim_std: 0.04215393690882231
    ratio: 1.1037652713823547
    completed: true
checks:
  []
chosen:
  - key: control.c_V
    rows:
      - none
      - autonomous
    value: 0.015
    among:
      - 0.005
      - 0.01
      - 0.015
      - 0.025
      - 0.035
      - 0.05
      - 0.1
    basis: the lowest None-row objective of the seven, each refitted on the None rows
