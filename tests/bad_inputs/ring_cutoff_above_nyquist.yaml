loop:
  control_rate_hz: 200
  ring: {cutoff_hz: 150}
