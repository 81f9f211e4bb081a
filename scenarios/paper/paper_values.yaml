# The paper's numbers (Castillo-Cruces & Wahrburg, Robotica 2009), read by the
# regression tests (tests/paper/) and by `vfsim reproduce` for REPORT.md.
# Mean position (mm) and orientation (deg) error, Eq. (19).
table1:  # Sec. 5.2.1, translational VF along base y
  none:       {pos_mm: 6.4582, ori_deg: 0.3044}
  manual:     {pos_mm: 0.1006, ori_deg: 0.3492}
  autonomous: {pos_mm: 0.1012, ori_deg: 0.0831}
table2:  # Sec. 5.2.2, rotational VF: a 360 deg pivot about base z
  none:       {pos_mm: 3.1758, ori_deg: 2.4977}
  manual:     {pos_mm: 3.4864, ori_deg: 0.0440}
  autonomous: {pos_mm: 0.435,  ori_deg: 0.0495}
# Sec. 5.1, Fig. 5 (no numbers in the text): no compensation at k_d = 0,
# faster compensation as k_d grows, no significant improvement past 0.9.
kd_values: [0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99]
gains: {k_d: 0.9, k_V: 5}
# The one finding the simulation does not reproduce, with the evidence that
# no reading in reach gives it together with the others
# (scenarios/paper/README.md, "Table I's manual orientation"). tests/paper
# asserts that it still does not hold (so that a model that reproduces it
# says so) and that both halves of the evidence still stand; REPORT.md lists
# it as not held.
deviations:
  translational.manual_ori_about_none: >-
    Under hard guidance, with e_V in SI units, manual compensation can only
    turn the tool toward the fixture, so its orientation error in translation
    is what the arm's own imperfections leave; every such source in the model
    (servo lag, transport delay, per-joint velocity-gain error) that gives
    Table I's 0.35 deg also drives the uncompensated pivot at least 6x past
    Table II's 3.2 mm (the model's ratio of the two is 0.008-0.019 deg/mm, the
    paper's 0.110). Read with e_V in millimetres inside Eq. 15 the finding
    holds, but k_d then no longer grades the compensation of Sec. 5.1 (Fig. 5).
