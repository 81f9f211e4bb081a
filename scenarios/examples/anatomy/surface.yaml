# A surface fixture (README.md beside this file): a ball-tipped probe
# (R 10 mm, models/tools/probe.xml) guided over the sphere of
# models/anatomy/organs.xml (R 30 mm, centred at (550, 80, 300) mm), the
# ball on its surface: `offset_mm: 10`, so the TCP (the ball's centre) is
# guided on the sphere of R 40 mm about the same centre, as an ultrasound
# probe is kept on an organ while it sweeps. The tangent plane at the
# TCP's closest point is the two linear units; no angular unit, so the
# probe keeps its orientation. The hand drags it 25 mm one way across the
# top and 50 mm back, down the sphere's side, then presses it down 5 N and
# pulls it up and sideways 8 N: the fixture lets through what is along the
# surface.
base:
  duration_s: 18
  robot: {model: anatomy/organs.xml, tool: probe}
  target: {p_mm: [550, 80, 340], rpy_deg: [0, 180, 0]}
  start:
    tcp: {p_mm: [550, 80, 340], rpy_deg: [0, 180, 0]}   # the ball on the sphere's top
  fixture:
    surface: {geom: organ_sphere, offset_mm: 10}
  control: {c_V: 0.015}
  hand:
    script:
      - hold: {duration_s: 0.3}
      - stroke: {direction: [0, 1, 0], amplitude_mm: 25, speed_mps: 0.02}
      - stroke: {direction: [0, 1, 0], amplitude_mm: -50, speed_mps: 0.02}
      - push: {duration_s: 2, force_N: [0, 0, -5]}
      - push: {duration_s: 2, force_N: [6, 0, 5.3]}
scenarios:
  none:       {control: {mode: none}}
  manual:     {control: {mode: manual, c_V: 0}}
  autonomous: {control: {mode: autonomous}}
