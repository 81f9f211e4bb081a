control:
  mode: combined
  thresholds:
    ori_manual_deg: 1
    ori_autonomous_deg: 3
