hand:
  script:
    - fly: {duration_s: 1}
