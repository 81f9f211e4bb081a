target: {p_mm: 5}
