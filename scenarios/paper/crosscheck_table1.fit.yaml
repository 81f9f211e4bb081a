# Written by vfsim 0.1.0 calibrate from crosscheck_table1.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/crosscheck_table1.yaml -j 2 --write
objective: 0.22000445629378207
evaluations: 39
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 200
    velocity_scale_error: 0
  hand:
    effort:
      bias_fraction: 0.5
experiments:
  pivot:
    {}
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 4.055918205592839
    sim_std: 0.046521698302085336
    ratio: 0.6280261072114272
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.3232715592410862
    sim_std: 0.004083824482927963
    ratio: 1.0619959239194685
    completed: true
checks:
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 1.877041573586848
    sim_std: 0.09131699564155557
    ratio: 0.5910452716124592
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.928238488901013
    sim_std: 0.18946983234611928
    ratio: 1.172373979621657
    completed: true
