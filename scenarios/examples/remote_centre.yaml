# A remote centre of motion: the pointer's tip held at a point (three angular
# units: every rotation allowed, no translation), autonomous compensation, the
# hand turning the tool about the vertical at 45 deg/s with c_U_angular 0.5.
# The hand's part of the twist is limited first and the compensation kept
# (controller/README.md). At this admittance the pointer's inertia, which
# the wrist sensor feels, drives the angular admittance loop into an
# oscillation near the tick's Nyquist frequency without the sensor's processing
# (named by the ring diagnostic); the paper's processing, the mean over each
# tick and the 15 Hz low-pass (the sensor's defaults), damps it
# (scenarios/README.md, "Fixtures").
duration_s: 8
robot: {model: pa10.xml, tool: pointer}
target: {p_mm: [500, 0, 300], rpy_deg: [0, 135, 0]}
start:
  tcp: {p_mm: [500, 0, 300], rpy_deg: [0, 135, 0]}
  ik_seed_deg: [0, -28, 137, 180, -26, 180]
fixture:
  units:
    - {kind: angular, frame: base, direction: [1, 0, 0]}
    - {kind: angular, frame: base, direction: [0, 1, 0]}
    - {kind: angular, frame: base, direction: [0, 0, 1]}
control: {mode: autonomous, c_U_angular: 0.5}
hand:
  script:
    - rotate: {axis: [0, 0, 1], angle_deg: 360, angular_speed_dps: 45}
