# The moving pivot of moving_pivot.yaml, its motion a recorded track instead
# of a sine: pivot_track.csv, 30 Hz rows of the pivot's offset (as an optical
# tracker logs it), each reaching the controller 20 ms late with 0.05 mm of
# noise. The summary's `tracking` is against the track itself.
duration_s: 10
target:
  motion: {track_csv: pivot_track.csv, nav_latency_s: 0.02, nav_noise_mm: 0.05}
fixture:
  units:
    - {kind: angular, frame: target, direction: [1, 0, 0]}
    - {kind: angular, frame: target, direction: [0, 1, 0]}
    - {kind: angular, frame: target, direction: [0, 0, 1]}
control: {mode: autonomous, c_U_angular: 0.05}
hand: {enabled: false}
