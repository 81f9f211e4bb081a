duration_s: 1e9
