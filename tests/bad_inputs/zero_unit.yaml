fixture:
  units:
    - {kind: linear, frame: base, direction: [0, 0, 0], name: l1}
