# The Panda (models/panda.xml) with the pointer, its tip held at a remote
# centre of motion (three angular units: every rotation allowed, no
# translation), autonomous compensation. The hand tilts the tool about a
# horizontal axis through the tip, 25 deg out and back; the arm's seven
# joints keep the tip still while the elbow's self-motion is held near the
# middle of the joints' ranges in the null space.
duration_s: 5
robot:
  model: panda.xml
  tool: pointer
  names: {joints: joint1 joint2 joint3 joint4 joint5 joint6 joint7,
          actuators: actuator1 actuator2 actuator3 actuator4 actuator5 actuator6 actuator7}
target: {p_mm: [450, 0, 250], rpy_deg: [180, 0, 0]}
start:
  ik_seed_deg: [0, -10, 0, -140, 0, 130, 45]
fixture:
  units:
    - {kind: angular, frame: base, direction: [1, 0, 0]}
    - {kind: angular, frame: base, direction: [0, 1, 0]}
    - {kind: angular, frame: base, direction: [0, 0, 1]}
control: {mode: autonomous, c_U_angular: 0.5}
hand:
  script:
    - hold: {duration_s: 0.5}
    - rotate: {axis: [0, 1, 0], angle_deg: 25, angular_speed_dps: 20}
