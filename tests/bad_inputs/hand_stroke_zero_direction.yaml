hand:
  script:
    - hold: {duration_s: 1}
    - stroke: {direction: [0, 0, 0]}
