start:
  joints_deg: [0, 15, 100, 0, -25, -90]
  tcp: {p_mm: [621, 0, 548], rpy_deg: [-90, 0, -90]}
