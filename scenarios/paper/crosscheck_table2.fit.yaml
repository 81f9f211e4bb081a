# Written by vfsim 0.2.0 calibrate from crosscheck_table2.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 --write
objective: 6.512385168822631e-07
evaluations: 49
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 4.614113769512512
  hand:
    effort:
      bias_N: 4.241276770425356
experiments:
  pivot:
    {}
  translational:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 4.614113769512512
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: ""
    value: 4.241276770425356
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.1734638431376316
    sim_std: 0.02100483857991461
    ratio: 0.9992643879141103
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.496872817285144
    sim_std: 0.02637523643991774
    ratio: 0.9996688222305098
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 2.193405647813182
    sim_std: 0.013328144240511817
    ratio: 0.3396311120456446
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.44969968498544377
    sim_std: 0.006644854702547463
    ratio: 1.4773314224226142
    completed: true
