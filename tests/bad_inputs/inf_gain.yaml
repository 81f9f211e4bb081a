control: {c_U_angular: .inf}
