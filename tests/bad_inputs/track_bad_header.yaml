target:
  motion: {track_csv: track_bad_header.csv}
