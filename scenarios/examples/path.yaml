# A path fixture (Bettini's original): an L in the vertical plane in front of
# the arm, 100 mm along base y, then 60 mm up, the corner's tangent blended
# over 10 mm each side. No rotation is allowed (no angular units). The hand
# drags the handle diagonally, up and along; the fixture lets through only
# the part along the path, and autonomous compensation keeps the tool on it.
duration_s: 10
start:
  tcp: {p_mm: [621, -50, 548], rpy_deg: [-90, 0, -90]}
fixture:
  path:
    frame: base
    corner_blend_mm: 10
    waypoints:
      - {p_mm: [621, -50, 548]}
      - {p_mm: [621, 50, 548]}
      - {p_mm: [621, 50, 608]}
control: {mode: autonomous, c_V: 0}
hand:
  script:
    - hold: {duration_s: 0.5}
    - stroke: {direction: [0, 1, 0.6], amplitude_mm: 130, speed_mps: 0.03}
