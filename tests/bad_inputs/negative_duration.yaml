duration_s: -3
