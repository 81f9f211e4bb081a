target: &t {p_mm: [621, 0, 548], rpy_deg: [-90, 0, -90]}
start: {tcp: *t}
