duration_s: 1
fixture:
  units:
    - {kind: linear, directon: [0, 1, 0]}
