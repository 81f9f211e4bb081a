# Written by vfsim 0.1.0 calibrate from crosscheck_table2.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 --write
objective: 0.003515435408420242
evaluations: 33
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 250
  hand:
    effort:
      bias_N: 0
experiments:
  translational:
    {}
parameters:
  - key: servo.bandwidth_hz
    experiment: ""
    value: 250
    min: 30
    max: 250
    at_bound: max
  - key: hand.effort.bias_N
    experiment: ""
    value: 0
    min: 0
    max: 8
    at_bound: min
residuals:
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
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 0.15519040254074365
    sim_std: 0.04212759116842373
    ratio: 0.024029977786495255
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.10465955038997743
    sim_std: 0.0074383978787597275
    ratio: 0.3438224388632636
    completed: true
