# Written by vfsim 0.1.0 calibrate from calibration.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/calibration.yaml -j 2 --write
objective: 0.05154975230754451
evaluations: 31
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 250
experiments:
  translational:
    hand:
      effort:
        bias_N: 4.091006891522426
  pivot:
    hand:
      effort:
        bias_N: 0
parameters:
  - key: servo.bandwidth_hz
    experiment: ""
    value: 250
    min: 30
    max: 250
    at_bound: max
  - key: hand.effort.bias_N
    experiment: translational
    value: 4.091006891522426
    min: 0
    max: 8
    at_bound: no
  - key: hand.effort.bias_N
    experiment: pivot
    value: 0
    min: 0
    max: 8
    at_bound: min
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 5.650070267868416
    sim_std: 0.01422340405694406
    ratio: 0.8748676516472726
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.3621354700138608
    sim_std: 0.001371441639482105
    ratio: 1.1896697438037478
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.368225306335053
    sim_std: 0.04287636905366313
    ratio: 1.0605911286400445
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.5162732135371044
    sim_std: 0.05493756216151255
    ratio: 1.007436126651361
    completed: true
checks:
  []
chosen:
  - key: control.c_V
    rows:
      - none
      - autonomous
    value: 0.025
    among:
      - 0
      - 0.015
      - 0.025
      - 0.035
      - 0.05
      - 0.1
    basis: the lowest None-row objective of the six, each refitted on the None rows
