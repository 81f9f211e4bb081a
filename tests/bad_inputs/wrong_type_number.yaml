duration_s: fast
