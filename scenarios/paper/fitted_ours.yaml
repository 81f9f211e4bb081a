# Written by vfsim 0.2.0 calibrate from calibration_ours.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/calibration_ours.yaml -j 2 --write
objective: 2.680919446687444
evaluations: 20
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 5.264984428479813
  hand:
    effort:
      bias_N: 4.1934273731094756
experiments:
  translational:
    {}
  pivot:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 5.264984428479813
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: ""
    value: 4.1934273731094756
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 2.1487888350754973
    sim_std: 0.012796077317053874
    ratio: 0.3327225597032451
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.8821925267598536
    sim_std: 0.013234572433236684
    ratio: 2.898135764651293
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 2.797494403186471
    sim_std: 0.016523798720137487
    ratio: 0.8808786457542889
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 4.403841032167767
    sim_std: 0.04988671654995347
    ratio: 1.7631585187043148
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
