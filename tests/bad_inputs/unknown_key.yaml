duraton_s: 3
