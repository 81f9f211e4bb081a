fixture:
  units:
    - {kind: linear, frame: world, direction: [0, 1, 0], name: l1}
