# The prediction bands' study: people drawn from the hand's documented human
# ranges, each person's six table rows run (the robot, the servo and the
# sensor as fitted), and the people kept whose four None cells agree with the
# paper's; the predicted cells' bands over them (REPORT.md, "Prediction bands
# conditioned on the None rows").
#   vfsim reproduce -j 2 --posterior --resume   # writes results/posterior/people.csv
# The tolerance below was written before any predicted cell of the study was
# looked at, from the None rows' fit alone.
kind: posterior
draws: 256
seed: 1
tolerance:
  factor: 2.5
  basis: >-
    The joint fit of one person's values leaves the None cells within a factor
    2.03 of the paper's (Table I's orientation; its position at 0.51x): that is
    the model's form error on the None rows, which no person can be asked to
    beat. A quarter more (2.5) allows one trial's seed against the fit's three
    (the pivot's None position varies by about 10 % between seeds). The
    paper's four-digit values add nothing at this scale.
uncited:
  # The human ranges whose basis names no source (sim/README.md: "ours"):
  # the bands are also given with these held at their defaults and widened.
  keys:
    - hand.pace
    - hand.impedance.stiffness_N_per_m
    - hand.impedance.damping_Ns_per_m
    - hand.impedance.rot_stiffness_Nm_per_rad
    - hand.impedance.rot_damping_Nms_per_rad
    - hand.imperfections.off_axis_force_N
    - hand.imperfections.off_axis_torque_Nm
    - hand.imperfections.tremor_force_N
    - hand.imperfections.tremor_torque_Nm
    - hand.effort.max_lead_mm
    - hand.effort.max_lead_deg
    - hand.effort.wrist_share
  draws: 128
  widen: 1.5
