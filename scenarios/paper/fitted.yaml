# Written by vfsim 0.1.0 calibrate from calibration.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/calibration.yaml -j 2 --write
objective: 0.3697908997589653
evaluations: 36
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 126.36737574600971
    velocity_scale_error: 0.0004778360013514853
experiments:
  translational:
    hand:
      effort:
        bias_fraction: 0.38844931021002505
  pivot:
    hand:
      effort:
        bias_fraction: 0.291089784402211
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 3.593505260730425
    sim_std: 0.027014663426370288
    ratio: 0.5564252052786265
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.3072876058455843
    sim_std: 0.007888393893047062
    ratio: 1.0094862215689366
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.1665799478664853
    sim_std: 0.3134161483672867
    ratio: 0.9970967780926019
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.935061738880539
    sim_std: 0.19326570032794116
    ratio: 1.1751057928816668
    completed: true
checks:
  []
