hand:
  effort:
    bias_direction: [0, 0, 0]
