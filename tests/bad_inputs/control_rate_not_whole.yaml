loop: {control_rate_hz: 200.5}
