target: {p_mm: [600, .nan, 500]}
