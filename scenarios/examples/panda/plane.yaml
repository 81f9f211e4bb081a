# The Franka Emika Panda (7 joints, models/panda.xml) under a plane fixture:
# two linear units span the horizontal plane through the target, the tool
# pointing down. The hand pushes the handle diagonally, along and down into
# the plane; the fixture lets through only the part within it, and autonomous
# compensation keeps the tool at the plane's height. The arm's seventh joint
# is resolved in the Jacobian's null space (loop.null_space_gain_per_s,
# models/README.md).
duration_s: 10
robot:
  model: panda.xml
  names: {joints: joint1 joint2 joint3 joint4 joint5 joint6 joint7,
          actuators: actuator1 actuator2 actuator3 actuator4 actuator5 actuator6 actuator7}
target: {p_mm: [450, 0, 400], rpy_deg: [180, 0, 0]}
start:
  ik_seed_deg: [0, -30, 0, -140, 0, 110, 45]
fixture:
  units:
    - {kind: linear, frame: base, direction: [1, 0, 0]}
    - {kind: linear, frame: base, direction: [0, 1, 0]}
control: {mode: autonomous, c_V: 0}
hand:
  script:
    - hold: {duration_s: 0.5}
    - stroke: {direction: [0.5, 1, -0.5], amplitude_mm: 120, speed_mps: 0.04}
