# Written by vfsim 0.2.0 calibrate from calibration_ours.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/calibration_ours.yaml -j 2 --write
objective: 2.4023736476079725
evaluations: 22
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 6.4006481578668435
  hand:
    effort:
      bias_N: 3.757621588981535
experiments:
  translational:
    {}
  pivot:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 6.4006481578668435
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: ""
    value: 3.757621588981535
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 2.192564895765275
    sim_std: 0.0030422623265100703
    ratio: 0.3395009283957256
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.8653913117079297
    sim_std: 0.004399262609684555
    ratio: 2.842941234257325
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 2.916716514781551
    sim_std: 0.03550360601851793
    ratio: 0.9184194580205147
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 3.6137613546534064
    sim_std: 0.027272389624216412
    ratio: 1.4468356306415529
    completed: true
checks:
  []
chosen:
  - key: control.c_V
    rows:
      - none
      - autonomous
    value: 0.01
    among:
      - 0.005
      - 0.01
      - 0.015
      - 0.025
      - 0.035
      - 0.05
      - 0.1
    basis: the lowest None-row objective of the seven, each refitted on the None rows
