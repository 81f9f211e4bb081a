# A resection volume to stay inside (README.md beside this file): the
# ellipsoid of models/anatomy/organs.xml (semi-axes 40, 25, 15 mm, turned
# 30 deg about z, centred at (550, -90, 300) mm) as a keep_in mesh boundary:
# the tool may go anywhere inside the planned volume and nowhere out of it.
# The drill's tip starts at the centre, free to translate (three linear
# units); the hand pushes it out along the long axis, then up and sideways.
duration_s: 7
robot: {model: anatomy/organs.xml, tool: drill}
target: {p_mm: [550, -90, 300], rpy_deg: [0, 180, 0]}
start:
  tcp: {p_mm: [550, -90, 300], rpy_deg: [0, 180, 0]}
fixture:
  units:
    - {kind: linear, direction: [1, 0, 0]}
    - {kind: linear, direction: [0, 1, 0]}
    - {kind: linear, direction: [0, 0, 1]}
  boundaries:
    - {shape: mesh, geom: organ_ellipsoid, side: keep_in, clearance_mm: 2, influence_mm: 5}
control: {mode: none, c_V: 0}
hand:
  script:
    - hold: {duration_s: 0.3}
    - push: {duration_s: 3, force_N: [17, 10, 0]}     # along the long axis (30 deg from x), 19.7 N
    - push: {duration_s: 3.5, force_N: [0, -12, 15]}  # up and across, 19.2 N
