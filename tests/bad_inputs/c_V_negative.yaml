control: {c_V: -0.1}
