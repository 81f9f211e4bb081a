# Written by vfsim 0.1.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.04803507390124204
evaluations: 42
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 250
  hand:
    effort:
      bias_N: 4.091608025438488
experiments:
  pivot:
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
    value: 4.091608025438488
    min: 0
    max: 8
    at_bound: no
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 5.650931167349464
    sim_std: 0.014247376042963115
    ratio: 0.8750009549641485
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.3621786918085448
    sim_std: 0.0013695285828818848
    ratio: 1.1898117339308305
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 2.931812835914266
    sim_std: 0.016701942195539825
    ratio: 0.9231730070893212
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 4.9990824558582965
    sim_std: 0.0848685578822088
    ratio: 2.0014743387349547
    completed: true
