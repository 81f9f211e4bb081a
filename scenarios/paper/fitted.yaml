# Written by vfsim 0.1.0 calibrate from calibration.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
command: vfsim calibrate scenarios/paper/calibration.yaml -j 2 --write
objective: 0.2515286253625386
evaluations: 44
shared:
  loop:
    command_delay_steps: 11
  servo:
    bandwidth_hz: 137.8849872313277
    velocity_scale_error: 0.0002798300177982481
experiments:
  translational:
    hand:
      effort:
        bias_fraction: 0.49937819417642054
  pivot:
    hand:
      effort:
        bias_fraction: 0.16065064789997616
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 4.053378417730872
    sim_std: 0.04643598022828429
    ratio: 0.6276328416169942
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.32831210106577274
    sim_std: 0.004291334660290329
    ratio: 1.0785548655248776
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.1912434169363677
    sim_std: 0.1472478516210652
    ratio: 1.0048628430431286
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.959811222039286
    sim_std: 0.18900830831554624
    ratio: 1.185014702341869
    completed: true
checks:
  []
