# Good, with two scenarios: needs --name.
base: {duration_s: 0.5}
scenarios:
  a: {control: {mode: manual}}
  b: {control: {mode: none}}
