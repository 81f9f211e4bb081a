duration_s: 2
control: {mode: manual
