# Written by vfsim 0.1.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.1866681554163223
evaluations: 45
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 199.66
    velocity_scale_error: 0
  hand:
    effort:
      bias_N: 2
experiments:
  pivot:
    {}
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 4.208298263941201
    sim_std: 0.05080910139398561
    ratio: 0.6516209259454959
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.3222120161670374
    sim_std: 0.007704534883189717
    ratio: 1.058515164806299
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 1.9375174124612877
    sim_std: 0.06982748568892799
    ratio: 0.6100879817561835
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.925535421623032
    sim_std: 0.1979169436994004
    ratio: 1.1712917570657133
    completed: true
