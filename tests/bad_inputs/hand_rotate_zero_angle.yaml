hand:
  script:
    - rotate: {angle_deg: 0}
