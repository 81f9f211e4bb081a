fixture:
  units:
    - {kind: helical, frame: base, direction: [0, 0, 1], name: h}
