# A good scenario, for the bad flag sets.
duration_s: 0.5
control: {mode: autonomous}
