hand:
  imperfections:
    tremor_hz: [12, 8]
