# The paper's calibration (issue 10's protocol, enforced by `protocol: paper`):
# fitted on the None rows of Tables I and II only, with the scenarios' own
# reading of the equations (the paper's, as written); robot, servo and sensor
# values shared by both experiments, and one person's hand: the forearm's
# weight on the handle shared too; no controller setting fitted. The manual
# and autonomous rows and the k_d sweep are predictions. README.md
# ("Calibration") says what each value is and why the others are not fitted;
# calibration_ours.yaml fits the same values under our reading.
#   vfsim calibrate scenarios/paper/calibration.yaml -j 2 -o out/fit --write
# writes fitted.yaml, which the paper's scenarios read.
kind: calibration
protocol: paper
output: fitted.yaml
paper_values: paper_values.yaml   # where the targets' `paper:` keys are looked up
algorithm: bobyqa
budget: {evaluations: 120, xtol: 0.002}
seeds: [1, 2, 3]
fixed:
  - key: loop.command_delay_steps
    value: 11
    basis: "the PA10's bus cycle (nominally 2 ms) plus one 5 ms cycle of the 200 Hz LabVIEW-RT loop: 7 ms = 10.8 steps at 1538 Hz"
  - key: servo.bandwidth_hz
    value: 120
    basis: "not published, and no cell depends on it once the integrator's gain is fitted (the None rows fix k_i = k_p 2 pi corner, not k_p: 150 Hz and 185 Hz along the fit's valley give the 12 cells to 4 digits); 120 Hz makes each joint's loop well damped on its inertia with any corner the fit may choose (zeta = sqrt(bandwidth / corner) / 2 >= 0.77 up to its 50 Hz bound)"
knobs:
  # The velocity loop's integrator corner (k_i = k_p 2 pi corner, k_p =
  # M_jj 2 pi bandwidth): not published. It is what the None rows fix: the
  # servo's lag behind a slow command is the torque its integrator holds
  # (the joints' Coulomb friction, gravity's changes) over k_i. 1 to 50 Hz:
  # an integral time of at most 160 ms, and with the 120 Hz bandwidth a
  # loop no less damped than zeta = 0.77.
  - {key: servo.integral_corner_hz, min: 1, max: 50, start: 10, shared: true}
  - {key: hand.effort.bias_N, min: 0, max: 8, start: 2, shared: true}
# Not given by the paper, chosen by refitting each candidate on the None rows
# (README.md, "The readings weighed"): the c_V of no and autonomous compensation.
chosen:
  - key: control.c_V
    rows: [none, autonomous]
    value: 0.015
    among: [0.005, 0.01, 0.015, 0.025, 0.035, 0.05, 0.1]
    basis: "the lowest None-row objective of the seven, each refitted on the None rows"
targets:
  - {scenario: translational.yaml, name: none, metric: mean_pos_mm, paper: table1.none.pos_mm}
  - {scenario: translational.yaml, name: none, metric: mean_ori_deg, paper: table1.none.ori_deg}
  - {scenario: pivot.yaml, name: none, metric: mean_pos_mm, paper: table2.none.pos_mm}
  - {scenario: pivot.yaml, name: none, metric: mean_ori_deg, paper: table2.none.ori_deg}
