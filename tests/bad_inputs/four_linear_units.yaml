fixture:
  units:
    - {kind: linear, frame: base, direction: [1,0,0], name: l0}
    - {kind: linear, frame: base, direction: [0,1,0], name: l1}
    - {kind: linear, frame: base, direction: [0,0,1], name: l2}
    - {kind: linear, frame: base, direction: [1,1,1], name: l3}
