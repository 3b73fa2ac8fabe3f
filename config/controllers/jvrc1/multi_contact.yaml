# Whole-body controller preset for JVRC-1 in multi-contact: ../multi_contact.yaml (Table 2's
# "Multi-contact" column, section 5.2's K = 20 diag(M)) with one change: tasks.chest.frame is
# WAIST_R_S, JVRC-1's chest link (docs/your_robot.md).
preset: jvrc1_multi_contact
tasks:
  posture: {kp: 800, kd: 200, weight: 10, target: start}  # q; target: start or default
  base: {kp: 500, kd: 100, weight: 10000, mask: [0, 0, 1, 1, 1, 1]}
  chest: {kp: 500, kd: 100, weight: 1000, mask: [0, 0, 0, 1, 0.1, 1], frame: WAIST_R_S}  # rotCh 1 0.1 1
  feet:
    pose: {kp: 1000, kd: 100, weight: 10000}
    admittance:
      null_space: true
      force: {kp: 5.0e-3, kd: 1.0e-4}
      moment: {kp: 5.0e-2, kd: 1.0e-4}
      weight: 10000
    local_cop: {weight: 10}
  hands:
    pose: {kp: 1000, kd: 100, weight: 10000}
    admittance:
      null_space: true
      force: {kp: 5.0e-2, kd: 1.0e-4}
      moment: {kp: 5.0e-1, kd: 1.0e-4}
      weight: 10000
    local_cop: {weight: 10}
  com: {weight: 1.0e10, mask: [1, 1, 0]}
  zmp: {weight: 50, mask: [1, 1, 0.5]}
  force_distribution: {weight: 10}
  angular_momentum: {gain: 1, weight: 50, mask: [1, 1, 1]}
torque_law: {gain: diagonal_mass, lambda: 20.0, integral: true}             # K = 20 diag(M)
anti_windup:
  enabled: true
  torque_fraction: 0.1
  max_base_linear_acceleration: [0.5, 0.5, 10.0]
  max_base_angular_acceleration_deg: [5, 5, 5]
# Not in the paper (see docs/control.md); listed so that `--set controller.params.<key>` reaches them.
dcm: {enabled: true, poles: [3.0, 4.0, 20.0], zmp_response_rate: 25.0, integral_limit: 0.05, max_zmp_modification: 0.10}
estimator: {alpha1: 10.0, alpha2: 25.0, gamma: 10.0, yaw: plan}  # tilt observer gains (ref. [20]); base yaw: plan or gyro
joint_limits: {position_margin: 0.02, position_horizon: 0.1, velocity_horizon: 0.02, velocity_fraction: 1.0}
self_collision: {pairs: [], influence_distance: 0.08, safety_distance: 0.02, damping: 1.0, horizon: 0.02}
qp: {solver: auto, regularization: 1.0e-6, release_regularization: 1.0e3, max_iterations: 1000, time_limit_us: 0, time_limit_fraction: 0, contact_consistency: tasks, contact_acceleration_bound: 0, contact_hold_tolerance: 1.0e-6, contact_hold_min_force: 0}  # budget: time_limit_us, or this fraction of the control period (0: none); contact_consistency (issue 11.3, docs/control.md): tasks (Table 2's only), bounded_slack (each support contact's acceleration within ±contact_acceleration_bound) or hierarchical (a prioritised solve: the supports' accelerations first, held within ±contact_hold_tolerance); contact_hold_min_force > 0: a sensed contact is held only above that normal force (N)
# transitions.centroidal_replan (issue 10.5): off in this preset, which the variants of JVRC-1's
# 45° walk were measured with; the shipped walk (scenarios/jvrc1/multi_contact_walk.yaml) turns it
# on in its scenario, the DCM following the clock, with the ZMP modification bounded at 0.20 m
# (docs/control.md, "JVRC-1's 45° walk under the re-plan").
transitions: {ramp_time: 0.05, contact_force_threshold: 50.0, hand_contact_force_threshold: 50.0, max_phase_shift: 0.2, catch_up_time: 0.1, descent_speed: 0.0, measured_zmp_min_weight_fraction: 0.1, centroidal_replan: {enabled: false, dcm_time_constant: 0.3, max_zmp_shift: 0.10, zmp_smoothing_time: 0.02, height_bandwidth: 30.0, support_bound: false, support_margin: 0.01, dcm_follows_clock: false}}
safety: {decay_time: 0.2, joint_damping: 20.0}
measurement_check: {position_margin: 0.2, velocity_factor: 3.0, max_force: 1.0e4, max_torque: 2.0e3, max_acceleration: 200.0, max_angular_velocity: 30.0, max_time_step: 0.05}
torque_limit_fraction: 1.0
