control: {c_U_linear: 2}
