# The tool on soft tissue (README.md beside this file): a ball-tipped probe
# (R 10 mm, models/tools/probe.xml) over a block of liver
# (models/anatomy/liver.xml, its top at z = 300 mm). The fixture is a line
# along base x that lies with the ball 5 mm into the tissue (a planned path
# under the surface); the probe starts 10 mm above it, the ball 5 mm clear of
# the tissue, and the hand strokes along the line. Whatever brings the probe
# down to the line presses it into the tissue: the Sec. 6 question.
#
# The contact's stiffness is published data through a contact model:
#   liver, healthy, in vivo: shear modulus 2.05 kPa (MR elastography; Yin et
#   al., Clin Gastroenterol Hepatol 5:1207-1213, 2007), so E = 3 G = 6.2 kPa
#   (incompressible, nu = 0.5) and E* = E / (1 - nu^2) = 8.2 kPa;
#   a ball of R 10 mm pressed delta into a half-space (Hertz): dF/d(delta) =
#   2 E* sqrt(R delta), 116 N/m at delta = 5 mm, the spring below.
# The damper (1 N s/m) is chosen, not published: README.md says so.
# The *_stiff variants put cartilage in the liver's place: aggregate modulus
# 0.5-0.9 MPa (Mow & Guo, Annu Rev Biomed Eng 4:175-209, 2002), 0.7 MPa with
# nu ~ 0 for E*, the same ball at delta = 1 mm: 2 E* sqrt(R delta) = 4400 N/m.
base:
  duration_s: 16
  robot: {model: anatomy/liver.xml, tool: probe}
  target: {p_mm: [500, 0, 305], rpy_deg: [0, 180, 0]}   # the ball 5 mm into the tissue
  start:
    tcp: {p_mm: [500, 0, 315], rpy_deg: [0, 180, 0]}    # the ball 5 mm above it
  fixture:
    units:
      - {kind: linear, frame: base, direction: [1, 0, 0], name: path}
  tissue:
    geoms:
      - {geom: tissue, stiffness_N_per_m: 116, damping_Ns_per_m: 1}
  control: {c_U_linear: 0.005, c_U_angular: 0.333, c_V: 0.05, k_d: 0.9, k_V: 5}
  hand:
    script:
      - hold: {duration_s: 0.3}
      - stroke: {direction: [1, 0, 0], amplitude_mm: 40, speed_mps: 0.02}
      - stroke: {direction: [1, 0, 0], amplitude_mm: -40, speed_mps: 0.02}
scenarios:
  none:       {control: {mode: none}}
  manual:     {control: {mode: manual, c_V: 0}}
  autonomous: {control: {mode: autonomous}}
  # The same three with the contact taken out of what the law is given.
  none_oracle:       {control: {mode: none}, tissue: {law_sees: hand_only}}
  manual_oracle:     {control: {mode: manual, c_V: 0}, tissue: {law_sees: hand_only}}
  autonomous_oracle: {control: {mode: autonomous}, tissue: {law_sees: hand_only}}
  none_stiff:       {control: {mode: none}, tissue: {geoms: [{geom: tissue, stiffness_N_per_m: 4400, damping_Ns_per_m: 1}]}}
  manual_stiff:     {control: {mode: manual, c_V: 0}, tissue: {geoms: [{geom: tissue, stiffness_N_per_m: 4400, damping_Ns_per_m: 1}]}}
  autonomous_stiff: {control: {mode: autonomous}, tissue: {geoms: [{geom: tissue, stiffness_N_per_m: 4400, damping_Ns_per_m: 1}]}}
  autonomous_stiff_oracle: {control: {mode: autonomous}, tissue: {law_sees: hand_only, geoms: [{geom: tissue, stiffness_N_per_m: 4400, damping_Ns_per_m: 1}]}}
