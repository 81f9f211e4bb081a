# Sec. 5.2.2, Figs. 10-11, Table II: a pointer with the TCP at its tip,
# inclined 45 deg to a rotation axis parallel to base z through the pivot; an
# angular fixture about that axis; the hand turns the tool 360 deg and back.
base:
  duration_s: 26
  robot: {model: pa10.xml, tool: pointer}
  target: {p_mm: [500, 0, 300], rpy_deg: [0, 135, 0]}   # tool z 45 deg from -z_B
  start:
    tcp: {p_mm: [500, 0, 300], rpy_deg: [0, 135, 0]}
    ik_seed_deg: [0, -28, 137, 180, -26, 180]   # W2 at +180: room for the turn
  fixture:
    units:
      - {kind: angular, frame: base, direction: [0, 0, 1], name: a1}  # R_TAR^T a1, a1 = z
  control: {c_U_linear: 0.005, c_U_angular: 0.5, c_V: 0, k_d: 0.9, manual_coupling: per_block, k_V: 5}
  servo: {bandwidth_hz: 120}   # calibrated on the None rows: README.md
  hand:
    script:
      - rotate: {axis: [0, 0, 1], angle_deg: 360, angular_speed_dps: 45}
scenarios:
  none:       {control: {mode: none}}
  manual:     {control: {mode: manual}}
  autonomous: {control: {mode: autonomous}}
