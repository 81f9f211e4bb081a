# Resolved by vfsim 0.4.0: every field, defaults filled.
# `vfsim run` on this file repeats the run exactly.
kind: scenario
name: kd_sweep
duration_s: 14
seed: 1
robot:
  model: pa10.xml
  tool: none
target:
  p_mm: [621, 0, 548]
  rpy_deg: [-90, 0, -90]
start:
  ik_seed_deg: [0, 15, 100, 0, -25, -90]
  tcp:
    p_mm: [621, 0, 554]
    rpy_deg: [-90, 0, -90]
fixture:
  units:
    - kind: linear
      frame: base
      direction: [0, 1, 0]
      name: l1
  boundaries:
    []
  error_angle: full
  orientation_error: nearest
  bound:
    pos_mm: 10
    ori_deg: 10
  stop_on_violation: false
control:
  law: paper
  mode: manual
  c_U_linear: 0.005
  c_U_angular: 0.333
  c_V: 0
  k_d: 0.9
  manual_coupling: per_block
  manual_projection: banded
  manual_error_units: si
  k_V: 5
  deadband:
    force_N: 1
    torque_Nm: 0.05
  thresholds:
    pos_manual_mm: 2
    pos_autonomous_mm: 1
    ori_manual_deg: 2
    ori_autonomous_deg: 1
  limits:
    linear_mps: 0.1
    angular_radps: 0.5
hand:
  enabled: true
  pace: 1
  script:
    - stroke:
        direction: [0, 1, 0]
        amplitude_mm: 150
        speed_mps: 0.087
        count: 1
    - stroke:
        direction: [0, 1, 0]
        amplitude_mm: -150
        speed_mps: 0.087
        count: 1
  impedance:
    stiffness_N_per_m: 300
    damping_Ns_per_m: 20
    rot_stiffness_Nm_per_rad: 3
    rot_damping_Nms_per_rad: 0.2
  imperfections:
    off_axis_force_N: 0.5
    off_axis_torque_Nm: 0.05
    drift_hz: [0.1, 0.5]
    tremor_hz: [8, 12]
    tremor_force_N: 0.2
    tremor_torque_Nm: 0.01
    variation: 0.1
  effort:
    max_force_N: 20
    max_torque_Nm: 1.5
    max_lead_mm: 100
    max_lead_deg: 20
    wrist_share: 0.8
    bias_N: 4.1934273731094756
    bias_direction: [-0, -0, -1]
  perception:
    threshold_mm: 10
    threshold_deg: 5
tissue:
  law_sees: sum
  geoms:
    []
sensor:
  force_noise_N: 0.125
  torque_noise_Nm: 0.0026595744680851063
  force_offset_N: 2
  torque_offset_Nm: 0.05
  force_resolution_N: 0.125
  torque_resolution_Nm: 0.0026595744680851063
  force_range_N: 290
  torque_range_Nm: 10
  tare_s: 0.2
  mean_over_tick: true
  lowpass_hz: 15
  lowpass_order: 2
  gravity_compensation: true
servo:
  bandwidth_hz: 120
  integral_corner_hz: 5.264984428479813
  velocity_scale_error: 0
  velocity_offset_fraction: 0
loop:
  control_rate_hz: 200
  settle_s: 0.1
  stop_after_script_s: -1
  fault_stop_s: 0.5
  command_delay_steps: 11
  null_space_gain_per_s: 1
  ring:
    cutoff_hz: 20
    linear_mps: 0.002
    angular_radps: 0.01
    window_s: 0.5
    chatter_share: 0.5
record:
  ticks: true
  format: csv
faults:
  sensor_nan_at_s: -1
  qvel_nan_at_s: -1
  sensor_saturate_at_s: -1
  target_jump_at_s: -1
  target_jump_mm: [0, 0, 0]
