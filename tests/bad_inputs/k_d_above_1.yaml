control: {k_d: 1.5}
