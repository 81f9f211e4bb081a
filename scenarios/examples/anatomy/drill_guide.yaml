# A drill guide (README.md beside this file): the drill's tip guided down a
# planned axis (base z through x = 500, y = 0 mm) into a block of bone, while
# a forbidden-region mesh keeps the bit out of the canal beside the axis.
# The scene is models/anatomy/spine.xml: the block's top at z = 300 mm, the
# canal (R 6 mm, along x) centred 12 mm to -y at z = 280 mm, its surface 6 mm
# from the axis. The bit's radius (2 mm) is the boundary's clearance, so the
# bit's surface has 4 mm of room before the canal. The hand pushes down the
# axis, then toward the canal at its effort cap (20 N: sim/README.md).
base:
  duration_s: 8
  robot: {model: anatomy/spine.xml, tool: drill}
  target: {p_mm: [500, 0, 320], rpy_deg: [0, 180, 0]}   # tool z down the planned axis
  start:
    tcp: {p_mm: [500, 0, 320], rpy_deg: [0, 180, 0]}
  fixture:
    units:
      - {kind: linear, frame: base, direction: [0, 0, 1], name: drill_axis}
    boundaries:
      - {shape: mesh, geom: canal, side: keep_out, clearance_mm: 2, influence_mm: 3}
  # The paper's gains (scenarios/paper/translational.yaml); c_V softer than
  # the paper's 0.015 so that the push toward the canal moves the bit sideways
  # (4.5 mm/s at 18 N) and the boundary has something to hold.
  control: {c_U_linear: 0.005, c_U_angular: 0.333, c_V: 0.05, k_d: 0.9, k_V: 5}
  hand:
    script:
      - hold: {duration_s: 0.3}
      - push: {duration_s: 2.5, force_N: [0, 0, -8]}      # 40 mm/s down the axis: to 20 mm into the bone
      - push: {duration_s: 5, force_N: [0, -18, -8]}      # toward the canal, at the 20 N cap (|f| = 19.7 N)
scenarios:
  none:       {control: {mode: none}}                   # soft guidance: the push moves the bit sideways
  manual:     {control: {mode: manual, c_V: 0}}         # hard guidance, Bettini's compensation (Sec. 4.1)
  autonomous: {control: {mode: autonomous}}             # Eq. 18: k_V e_V against the push
