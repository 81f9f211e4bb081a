target:
  motion: {track_csv: no_such_track.csv}
