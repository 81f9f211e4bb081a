# The paper's calibration (issue 10's protocol, enforced by `protocol: paper`):
# fitted on the None rows of Tables I and II only; robot, servo and sensor
# values shared by both experiments; the hand's bias per experiment (a stroke
# is not a twist) within its documented human range; no controller setting
# fitted. The manual and autonomous rows and the
# k_d sweep are predictions. README.md ("Calibration") says what each value is
# and why the others are not fitted.
#   vfsim calibrate scenarios/paper/calibration.yaml -j 2 -o out/fit --write
# writes fitted.yaml, which the paper's scenarios read.
kind: calibration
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
  # The velocity loop's bandwidth: not published. At most 250 Hz: the
  # simulated loop turns unstable on this arm between 365 and 370 Hz (the
  # integrator and the coupled inertia, below explicit integration's ~490 Hz
  # bound), and 250 Hz keeps a margin of about 1.5 from it.
  - {key: servo.bandwidth_hz, min: 30, max: 250, start: 150, shared: true}
  - {key: hand.effort.bias_N, min: 0, max: 8, start: 2, shared: false}
# Not given by the paper, chosen by refitting each candidate on the None rows
# (README.md, "The readings weighed"): the c_V of no and autonomous compensation.
chosen:
  - key: control.c_V
    rows: [none, autonomous]
    value: 0.025
    among: [0, 0.015, 0.025, 0.035, 0.05, 0.1]
    basis: "the lowest None-row objective of the six, each refitted on the None rows"
targets:
  - {scenario: translational.yaml, name: none, metric: mean_pos_mm, paper: table1.none.pos_mm}
  - {scenario: translational.yaml, name: none, metric: mean_ori_deg, paper: table1.none.ori_deg}
  - {scenario: pivot.yaml, name: none, metric: mean_pos_mm, paper: table2.none.pos_mm}
  - {scenario: pivot.yaml, name: none, metric: mean_ori_deg, paper: table2.none.ori_deg}
