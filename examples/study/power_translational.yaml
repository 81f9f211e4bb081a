# The power of Table I's comparison: the translational task alone, once per
# participant and condition, under the paper's three rows (as
# compensation.yaml). `vfsim study power` runs it at each number of
# participants with fresh simulated people, again and again, and counts how
# often each pair of conditions is found different (results/study/).
kind: study
name: power_translational
tasks:
  - {name: translational, scenario: ../../scenarios/paper/translational.yaml, variant: none, set: {record.ticks: false}}
conditions:
  - {name: none, set: {control.mode: none, control.c_V: 0.015}}
  - {name: manual, set: {control.mode: manual, control.c_V: 0}}
  - {name: autonomous, set: {control.mode: autonomous, control.c_V: 0.015}}
trials: 1
order: latin_square
seed: 1
metrics: [metrics.err_pos_mm.mean]
participants: {simulated: 12}
