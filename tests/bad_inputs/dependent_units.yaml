fixture:
  units:
    - {kind: linear, frame: base, direction: [0, 1, 0], name: l1}
    - {kind: linear, frame: base, direction: [0, -2, 0], name: l2}
