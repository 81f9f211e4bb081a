# The paper's calibration (issue 10's protocol, enforced by `protocol: paper`):
# fitted on the None rows of Tables I and II only; robot, servo and sensor
# values shared by both experiments; the hand's bias per experiment (a stroke
# is not a twist) within its documented human range; no controller setting
# fitted. The manual and autonomous rows and the k_d sweep are predictions.
#   vfsim calibrate scenarios/paper/calibration.yaml -j 2 -o out/fit --write
# writes fitted.yaml, which the paper's scenarios read.
protocol: paper
output: fitted.yaml
paper_values: paper_values.yaml   # where the targets' `paper:` keys are looked up
algorithm: bobyqa
budget: {evaluations: 60, xtol: 0.002}
seeds: [1, 2, 3]
fixed:
  - key: loop.command_delay_steps
    value: 11
    basis: "the PA10's bus cycle (nominally 2 ms) plus one 5 ms cycle of the 200 Hz LabVIEW-RT loop: 7 ms = 10.8 steps at 1538 Hz"
knobs:
  - {key: servo.bandwidth_hz, min: 30, max: 200, start: 120, shared: true}
  - {key: servo.velocity_scale_error, min: 0, max: 0.1, start: 0.03, shared: true}
  - {key: hand.effort.bias_N, min: 0, max: 8, start: 2, shared: false}
targets:
  - {scenario: translational.yaml, name: none, metric: mean_pos_mm, paper: table1.none.pos_mm}
  - {scenario: translational.yaml, name: none, metric: mean_ori_deg, paper: table1.none.ori_deg}
  - {scenario: pivot.yaml, name: none, metric: mean_pos_mm, paper: table2.none.pos_mm}
  - {scenario: pivot.yaml, name: none, metric: mean_ori_deg, paper: table2.none.ori_deg}
