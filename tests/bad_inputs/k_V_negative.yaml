control: {k_V: -1}
