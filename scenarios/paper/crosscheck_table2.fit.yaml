# Written by vfsim 0.1.0 calibrate from crosscheck_table2.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 --write
objective: 0.024028893025809222
evaluations: 20
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 130.49411647095133
    velocity_scale_error: 0.0013365030563090908
  hand:
    effort:
      bias_N: 1
experiments:
  translational:
    {}
residuals:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.359096447099369
    sim_std: 0.330829386269683
    ratio: 1.0577166216699316
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.8859970301724145
    sim_std: 0.2181798115436541
    ratio: 1.155461836958968
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 2.6599309890363463
    sim_std: 0.027240606381680077
    ratio: 0.4118687852708721
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.26919939652780717
    sim_std: 0.012199219081497103
    ratio: 0.8843606981859631
    completed: true
