# The paper's comparison as a user study: the translational and the pivot
# task (Sec. 5.2) under the three ways of handling deviation error, each
# participant doing both tasks under every condition, twice, in a balanced
# Latin-square order. The participants are simulated: each a scripted hand
# whose documented human ranges (its stiffness, tremor, pace, effort...:
# `vfsim schema`, each range's basis) are drawn once for that person. The
# conditions are the paper's rows (scenarios/paper/translational.yaml and
# pivot.yaml): none and autonomous with the soft guidance c_V = 0.015, manual
# with the hard guidance the paper gives it.
kind: study
name: compensation
tasks:
  - {name: translational, scenario: ../../scenarios/paper/translational.yaml, variant: none, set: {record.ticks: false}}
  - {name: pivot, scenario: ../../scenarios/paper/pivot.yaml, variant: none, set: {record.ticks: false}}
conditions:
  - {name: none, set: {control.mode: none, control.c_V: 0.015}}
  - {name: manual, set: {control.mode: manual, control.c_V: 0}}
  - {name: autonomous, set: {control.mode: autonomous, control.c_V: 0.015}}
trials: 2
practice: 0
order: latin_square
seed: 1
metrics: [metrics.err_pos_mm.mean, metrics.err_ori_deg.mean, metrics.err_pos_mm.max, metrics.hand_force_max_N]
participants: {simulated: 12}
