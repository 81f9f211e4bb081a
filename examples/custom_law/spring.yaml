# The example law on the paper's translational fixture (a line along base y):
# the TCP starts 5 mm below the line, the hand strokes along it, and the
# spring pulls the tool back at no more than max_pull_mps.
duration_s: 6
start:
  tcp: {p_mm: [621, 0, 543], rpy_deg: [-90, 0, -90]}
fixture:
  units:
    - {kind: linear, frame: base, direction: [0, 1, 0]}
control:
  law: spring_to_path
  spring_to_path: {stiffness_per_s: 3, max_pull_mps: 0.002}
hand:
  script:
    - hold: {duration_s: 0.5}
    - stroke: {direction: [0, 1, 0], amplitude_mm: 60, speed_mps: 0.04}
