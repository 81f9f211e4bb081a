# Written by vfsim 0.2.0 calibrate from crosscheck_table2.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 --write
objective: 1.807674563807255e-08
evaluations: 24
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 25.88898997611103
  hand:
    effort:
      bias_N: 0.003147484408891563
experiments:
  translational:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 25.88898997611103
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: ""
    value: 0.003147484408891563
    min: 0
    max: 8
    at_bound: min
    moves_targets_by: 0.3836630457210378
residuals:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.175933771282587
    sim_std: 0.041318484632086254
    ratio: 1.0000421220739928
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.4973811104148034
    sim_std: 0.05587906982933181
    ratio: 0.9998723267064913
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 0.1530234756100873
    sim_std: 0.042292470608514716
    ratio: 0.02369444668949356
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.10325429537935785
    sim_std: 0.007565373357514053
    ratio: 0.3392059637955251
    completed: true
