duration_s: 2
control: {mode: manual}
duration_s: 30
