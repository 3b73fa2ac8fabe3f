# Whole-body controller preset for multi-contact locomotion: Table 2's "Multi-contact" column and
# section 5.2's torque-law gain K = 20 diag(M). Keys as in bipedal.yaml.
preset: multi_contact
tasks:
  posture: {kp: 800, kd: 200, weight: 10, target: start}  # q; target: start or default
  base: {kp: 500, kd: 100, weight: 10000, mask: [0, 0, 1, 1, 1, 1]}
  chest: {kp: 500, kd: 100, weight: 1000, mask: [0, 0, 0, 1, 0.1, 1], frame: torso_2_link}  # rotCh 1 0.1 1
  feet:
    pose: {kp: 1000, kd: 100, weight: 10000}
    contact_weight: 0   # not in the paper: the pose weight while in support (0: pose.weight; issue 11.3)
    support_target: planned   # not in the paper: the pose target in support, planned or touchdown (issue 11.3)
    admittance:
      null_space: true
      force: {kp: 5.0e-3, kd: 1.0e-4}
      moment: {kp: 5.0e-2, kd: 1.0e-4}
      weight: 10000
    local_cop: {weight: 10}
  hands:
    pose: {kp: 1000, kd: 100, weight: 10000}
    contact_weight: 0
    support_target: planned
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
  rescale_velocity_error: true
# Not in the paper (see docs/control.md); listed so that `--set controller.params.<key>` reaches them.
dcm: {enabled: true, poles: [3.0, 4.0, 20.0], zmp_response_rate: 25.0, integral_limit: 0.05, max_zmp_modification: 0.10}
estimator: {alpha1: 10.0, alpha2: 25.0, gamma: 10.0, yaw: plan, anchor: planned, accelerometer_calibration_time: 0}  # tilt observer gains (ref. [20]); base yaw: plan or gyro; eq. 13 anchor: planned or touchdown; IMU calibration: docs/bullet_sim.md
joint_limits: {position_margin: 0.02, position_horizon: 0.1, velocity_horizon: 0.02, velocity_fraction: 1.0}
self_collision: {pairs: [], influence_distance: 0.08, safety_distance: 0.02, damping: 1.0, horizon: 0.02}
qp: {solver: auto, regularization: 1.0e-6, release_regularization: 1.0e3, max_iterations: 1000, time_limit_us: 0, time_limit_fraction: 0.5, secondary_min_us: 1000, ipopt_tolerance: 1.0e-6, contact_consistency: tasks, contact_acceleration_bound: 0, contact_hold_tolerance: 1.0e-6, contact_hold_min_force: 0}  # budget of the chain: time_limit_us, or this fraction of the control period (0: none); Ipopt (fallback, its tolerance) starts only with secondary_min_us left; contact_consistency (issue 11.3, docs/control.md): tasks (Table 2's only), bounded_slack (each support contact's acceleration within ±contact_acceleration_bound) or hierarchical (a prioritised solve: the supports' accelerations first, held within ±contact_hold_tolerance); contact_hold_min_force > 0: a sensed contact is held only above that normal force (N)
# transitions.centroidal_replan (issue 10.5, docs/control.md "The centroidal reference under the plan
# clock"): off, the plan sampled at plan time; on, a pendulum re-planned every tick for the clock.
# On in this preset too since issue 10.5's diagnosis (docs/control.md, "The multi-contact walk
# under the plan clock": level walk seeds 1-10, 8 of 10 finish within 3 cm against 5 of 10 with
# the plan-time reference). At 50 N every palm hold of the plan clock runs to its 0.2 s timeout (a
# palm lands at σ = 0 and rests at <= 28 N); 10 N detects the palms but is not taken (same section).
transitions: {ramp_time: 0.05, contact_force_threshold: 50.0, hand_contact_force_threshold: 50.0, max_phase_shift: 0.2, catch_up_time: 0.1, descent_speed: 0.0, measured_zmp_min_weight_fraction: 0.1, centroidal_replan: {enabled: true, dcm_time_constant: 0.3, max_zmp_shift: 0.10, zmp_smoothing_time: 0.02, height_bandwidth: 30.0}}
safety: {decay_time: 0.2, joint_damping: 20.0}
measurement_check: {position_margin: 0.2, velocity_factor: 3.0, max_force: 1.0e4, max_torque: 2.0e3, max_acceleration: 200.0, max_angular_velocity: 30.0, max_time_step: 0.05}
torque_limit_fraction: 1.0
