# Whole-body controller preset for bipedal locomotion: Table 2's "Bipedal" column, section 5's
# torque-law gain K = 2 diag(M) and anti-windup parameters, with docs/control.md's TALOS
# retuning (K's rotor inertia) and, since issue 10.5, the centroidal re-plan and eq. 13 anchored
# at touchdown. The walking scenarios add 12.7's swing-foot fix (flat_walk.yaml): in the preset it
# costs the stands (docs/control.md, "The centroidal reference under the plan clock"). Every key
# is optional (the code's defaults are Table 2's / the paper's values); see docs/control.md.
preset: bipedal
tasks:
  posture: {kp: 800, kd: 200, weight: 10, target: start}  # q; target: start or default                                  # q
  base: {kp: 500, kd: 100, weight: 4000, mask: [0, 0, 1, 1, 1, 1]}          # poseB, mask 001111
  chest: {kp: 100, kd: 100, weight: 1000, mask: [0, 0, 0, 1, 1, 1], frame: torso_2_link}  # rotCh 111
  feet:
    pose: {kp: 500, kd: 50, weight: 3000}                                   # poseRF/poseLF
    admittance:                                                             # admiRF/admiLF
      null_space: true
      force: {kp: 1.0e-3, kd: 2.0e-4}
      moment: {kp: 5.0e-2, kd: 2.0e-4}
      weight: 3000
    local_cop: {weight: 10}                                                 # lcopRF/lcopLF
  hands:
    pose: {kp: 40, kd: 10, weight: 1000}                                    # poseRH/poseLH
    admittance:                                                             # admiRH/admiLH
      null_space: true
      force: {kp: 5.0e-3, kd: 1.0e-7}
      moment: {kp: 1.0e-2, kd: 1.0e-6}
      weight: 2000
    local_cop: {weight: 10}
  com: {weight: 1.0e10, mask: [1, 1, 0]}                                    # zmp-based com, 110
  zmp: {weight: 50, mask: [1, 1, 0.1]}                                      # zmp, 1 1 0.1
  force_distribution: {weight: 1}                                           # fdist
  angular_momentum: {gain: 1, weight: 50, mask: [1, 1, 5]}                  # angMom, 1 1 5
torque_law: {gain: diagonal_mass, lambda: 2.0, integral: true, rotor_inertia: 0.5}  # K = 2 (diag(M) + 0.5), see docs
anti_windup:                                                                # eqs. 27-29
  enabled: true
  torque_fraction: 0.1
  max_base_linear_acceleration: [0.5, 0.5, 10.0]
  max_base_angular_acceleration_deg: [5, 5, 5]
  rescale_velocity_error: true
# Not in the paper (see docs/control.md); listed so that `--set controller.params.<key>` reaches them.
dcm: {enabled: true, poles: [3.0, 4.0, 20.0], zmp_response_rate: 25.0, integral_limit: 0.05, max_zmp_modification: 0.10}
estimator: {alpha1: 10.0, alpha2: 25.0, gamma: 10.0, yaw: plan, anchor: touchdown, accelerometer_calibration_time: 0}  # tilt observer gains (ref. [20]); base yaw: plan or gyro; eq. 13 anchor: planned (the paper) or touchdown (issue 10.5); IMU calibration: docs/bullet_sim.md
joint_limits: {position_margin: 0.02, position_horizon: 0.1, velocity_horizon: 0.02, velocity_fraction: 1.0}
self_collision: {pairs: [], influence_distance: 0.08, safety_distance: 0.02, damping: 1.0, horizon: 0.02}
qp: {solver: auto, regularization: 1.0e-6, release_regularization: 1.0e3, max_iterations: 1000, time_limit_us: 0, time_limit_fraction: 0.5, secondary_min_us: 1000, ipopt_tolerance: 1.0e-6}  # budget of the chain: time_limit_us, or this fraction of the control period (0: none); Ipopt (fallback, its tolerance) starts only with secondary_min_us left
# transitions.centroidal_replan (issue 10.5, docs/control.md "The centroidal reference under the plan
# clock"): on, the CoM reference is a pendulum re-planned every tick for the plan clock's rate, so
# c, c', c'' and the DCM reference stay consistent through holds and catch-ups; off, the plan
# sampled at plan time with its unscaled velocity (a spurious DCM error of c'/omega at each hold).
# support_bound keeps the re-plan's ZMP in the loaded soles' hull: off, it measured worse on the
# entrance walk (0 of 17 yaws finish; docs/control.md "The entrance walk under the re-plan").
transitions: {ramp_time: 0.05, contact_force_threshold: 50.0, hand_contact_force_threshold: 50.0, max_phase_shift: 0.2, catch_up_time: 0.1, descent_speed: 0.0, measured_zmp_min_weight_fraction: 0.1, centroidal_replan: {enabled: true, dcm_time_constant: 0.3, max_zmp_shift: 0.10, zmp_smoothing_time: 0.02, height_bandwidth: 30.0, support_bound: false, support_margin: 0.01, dcm_follows_clock: false}}
safety: {decay_time: 0.2, joint_damping: 20.0}
measurement_check: {position_margin: 0.2, velocity_factor: 3.0, max_force: 1.0e4, max_torque: 2.0e3, max_acceleration: 200.0, max_angular_velocity: 30.0, max_time_step: 0.05}
torque_limit_fraction: 1.0
