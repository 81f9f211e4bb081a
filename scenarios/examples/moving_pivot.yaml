# A moving target: the pivot breathes 5 mm up and down with a 4 s period, and
# a navigation system measures it at 60 Hz, 20 ms late, with 0.05 mm of noise.
# The fixture is a remote centre (rotation about the pivot allowed, no
# translation); autonomous compensation keeps the TCP on the moving pivot.
# The summary's `tracking` gives the error against where the pivot was.
# Autonomous compensation is a first-order tracker at k_V: against a sine of
# amplitude A and frequency w it lags by A w / sqrt(w^2 + k_V^2), 1.50 mm here,
# plus what the measurement's delay adds.
duration_s: 12
target:
  motion: {amplitude_mm: [0, 0, 5], period_s: 4, nav_rate_hz: 60, nav_latency_s: 0.02, nav_noise_mm: 0.05}
fixture:
  units:
    - {kind: angular, frame: target, direction: [1, 0, 0]}
    - {kind: angular, frame: target, direction: [0, 1, 0]}
    - {kind: angular, frame: target, direction: [0, 0, 1]}
control: {mode: autonomous, c_U_angular: 0.05}
hand: {enabled: false}
