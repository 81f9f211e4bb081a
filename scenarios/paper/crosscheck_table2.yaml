# Cross-check: the knobs of calibration.yaml, the hand's bias shared by both
# experiments, fitted on Table 2's None row alone; the other table's None
# row is predicted (checks). Not read by any scenario; REPORT.md shows the
# result.
#   vfsim calibrate scenarios/paper/crosscheck_table2.yaml -j 2 -o out/cross2 --write
kind: calibration
protocol: paper
output: crosscheck_table2.fit.yaml
paper_values: paper_values.yaml   # where the targets' `paper:` keys are looked up
algorithm: bobyqa
budget: {evaluations: 60, xtol: 0.002}
seeds: [1, 2, 3]
fixed:
  - key: loop.command_delay_steps
    value: 11
    basis: "as in calibration.yaml"
  - key: servo.bandwidth_hz
    value: 120
    basis: "as in calibration.yaml"
knobs:
  - {key: servo.integral_corner_hz, min: 1, max: 50, start: 10, shared: true}
  - {key: hand.effort.bias_N, min: 0, max: 8, start: 2, shared: true}
targets:
  - {scenario: pivot.yaml, name: none, metric: mean_pos_mm, paper: table2.none.pos_mm}
  - {scenario: pivot.yaml, name: none, metric: mean_ori_deg, paper: table2.none.ori_deg}
checks:
  - {scenario: translational.yaml, name: none, metric: mean_pos_mm, paper: table1.none.pos_mm}
  - {scenario: translational.yaml, name: none, metric: mean_ori_deg, paper: table1.none.ori_deg}
