target: {p_mm: [2500, 0, 300], rpy_deg: [0, 0, 0]}
