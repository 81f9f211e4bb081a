# Written by vfsim 0.2.0 calibrate from crosscheck_table2.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 --write
objective: 1.5389709815434092e-05
evaluations: 38
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 120
    integral_corner_hz: 4.637336337096485
  hand:
    effort:
      bias_N: 5.340590110469503
experiments:
  pivot:
    {}
  translational:
    {}
parameters:
  - key: servo.integral_corner_hz
    experiment: ""
    value: 4.637336337096485
    min: 1
    max: 50
    at_bound: no
  - key: hand.effort.bias_N
    experiment: ""
    value: 5.340590110469503
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.1683462447835646
    sim_std: 0.024899058407304723
    ratio: 0.99765295194394
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.489866145700663
    sim_std: 0.02140378435473676
    ratio: 0.9968635727672109
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 3.2170581020709155
    sim_std: 0.004440147942102753
    ratio: 0.49813540956782315
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.6011756736474377
    sim_std: 0.0015756941948987934
    ratio: 1.9749529357668782
    completed: true
