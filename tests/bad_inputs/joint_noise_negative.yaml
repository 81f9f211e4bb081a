loop:
  joint_noise_deg: [0, 0, 0, 0.05, -0.05, 0.05]
