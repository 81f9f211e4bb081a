# Written by vfsim 0.2.0 calibrate from calibration.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/calibration.yaml -j 2 --write
objective: 0.044528306497022614
evaluations: 62
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 28.625095209456134
experiments:
  translational:
    hand:
      effort:
        bias_N: 4.120933311832249
  pivot:
    hand:
      effort:
        bias_N: 0.019500617148538076
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 28.625095209456134
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: translational
    value: 4.120933311832249
    min: 0
    max: 8
    at_bound: no
  - key: hand.effort.bias_N
    experiment: pivot
    value: 0.019500617148538076
    min: 0
    max: 8
    at_bound: min
    moves_targets_by: 0.38120145986313375
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 5.684629842009599
    sim_std: 0.014311036378359796
    ratio: 0.8802189219921339
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.35951386853409534
    sim_std: 0.001362025818807121
    ratio: 1.1810573867742948
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.102279582924588
    sim_std: 0.04062617184734933
    ratio: 0.9768497962480597
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.50542285793831
    sim_std: 0.055383040157066715
    ratio: 1.0030919878041038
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
