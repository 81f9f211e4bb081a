start:
  tcp: {p_mm:, [0, 0, 2900], rpy_deg: [0, 0, 0]}
