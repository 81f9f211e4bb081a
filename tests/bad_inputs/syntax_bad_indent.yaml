control:
  mode: manual
   k_d: 0.5
