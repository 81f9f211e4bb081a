# The Panda (models/panda.xml) on a path fixture: an L in the horizontal
# plane through the target, 100 mm along base y, then 80 mm along base x,
# the corner blended over 10 mm each side, the tool pointing down and no
# rotation allowed. The hand drags the handle diagonally; the fixture lets
# through only the part along the path, and autonomous compensation keeps the
# tool on it.
duration_s: 10
robot:
  model: panda.xml
  names: {joints: joint1 joint2 joint3 joint4 joint5 joint6 joint7,
          actuators: actuator1 actuator2 actuator3 actuator4 actuator5 actuator6 actuator7}
target: {p_mm: [450, -50, 400], rpy_deg: [180, 0, 0]}
start:
  ik_seed_deg: [0, -30, 0, -140, 0, 110, 45]
fixture:
  path:
    frame: base
    corner_blend_mm: 10
    waypoints:
      - {p_mm: [450, -50, 400]}
      - {p_mm: [450, 50, 400]}
      - {p_mm: [530, 50, 400]}
control: {mode: autonomous, c_V: 0}
hand:
  script:
    - hold: {duration_s: 0.5}
    - stroke: {direction: [0.3, 1, 0], amplitude_mm: 140, speed_mps: 0.05}
