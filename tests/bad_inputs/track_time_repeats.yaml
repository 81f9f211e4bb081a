duration_s: 1
target:
  motion: {track_csv: track_time_repeats.csv}
