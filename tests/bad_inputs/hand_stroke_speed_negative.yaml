hand:
  script:
    - stroke: {speed_mps: -1}
