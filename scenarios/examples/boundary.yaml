# A boundary fixture: a wall 20 mm to the side of the start (the half-space
# y > 20 mm is forbidden), the tool free to translate (three linear units, no
# rotation). The hand pushes straight at the wall with 15 N, then slides
# along it: the admittance toward the wall falls to zero over the last 10 mm,
# and the tool stops at it while moving freely along it.
duration_s: 6
fixture:
  units:
    - {kind: linear, direction: [1, 0, 0]}
    - {kind: linear, direction: [0, 1, 0]}
    - {kind: linear, direction: [0, 0, 1]}
  boundaries:
    - {shape: half_space, side: keep_out, point_mm: [621, 20, 548], normal: [0, 1, 0], influence_mm: 10}
control: {mode: none, c_V: 0}
hand:
  script:
    - hold: {duration_s: 0.3}
    - push: {duration_s: 3, force_N: [0, 15, 0]}
    - push: {duration_s: 2, force_N: [0, 15, 10]}
