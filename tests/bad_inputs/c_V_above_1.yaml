control: {c_V: 1.5}
