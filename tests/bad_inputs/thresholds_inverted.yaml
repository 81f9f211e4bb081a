control:
  mode: combined
  thresholds: {pos_manual_mm: 1, pos_autonomous_mm: 2}
