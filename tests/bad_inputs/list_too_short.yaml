target: {p_mm: [600, 0]}
