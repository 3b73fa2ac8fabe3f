# Whole-body controller preset for JVRC-1's bipedal locomotion: ../bipedal.yaml (Table 2's
# "Bipedal" column, section 5's K = 2 diag(M)) with three changes, each measured and explained in
# docs/your_robot.md:
#   1. tasks.chest.frame: WAIST_R_S, JVRC-1's chest link;
#   2. torque_law.rotor_inertia: 3.0 kg·m² (TALOS: 0.5): the reflected rotor inertia JVRC-1's
#      URDF lacks; without it Table 1's 5 N·m stiction holds the swinging ankle and hip-yaw joints
#      (diag(M) 0.01-0.02 kg·m²) and the feet land 2-4 cm off each step. 0.2 on the elbow and
#      wrist yaw: J_r in K but not in the plant meets the effective inertia of those two nearly
#      coaxial joints turning against each other (0.0006 kg·m²), and the sampled integral loop
#      diverges for J_r >= 0.5 there (dt λ_max(M_c⁻¹ K) = 2.4 > 2); 0.2 is the largest that keeps
#      it <= 1, a factor 2 from divergence (0.99);
#   3. estimator.yaw: gyro: JVRC-1's pelvis yaws against its planted feet in the weight transfers
#      (hip pitch-roll-yaw legs), which the plan's yaw cannot see: the walk turns 0.03 rad and
#      ends 7 cm to the side.
preset: jvrc1_bipedal
tasks:
  posture: {kp: 800, kd: 200, weight: 10, target: start}  # q; target: start or default                                  # q
  base: {kp: 500, kd: 100, weight: 4000, mask: [0, 0, 1, 1, 1, 1]}          # poseB, mask 001111
  chest: {kp: 100, kd: 100, weight: 1000, mask: [0, 0, 0, 1, 1, 1], frame: WAIST_R_S}  # rotCh 111; JVRC-1's chest link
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
torque_law:                                                                 # K = 2 (diag(M) + J_r), change 2
  gain: diagonal_mass
  lambda: 2.0
  integral: true
  rotor_inertia: 3.0
  rotor_inertia_joints: {L_ELBOW_Y: 0.2, R_ELBOW_Y: 0.2, L_WRIST_Y: 0.2, R_WRIST_Y: 0.2}
anti_windup:                                                                # eqs. 27-29
  enabled: true
  torque_fraction: 0.1
  max_base_linear_acceleration: [0.5, 0.5, 10.0]
  max_base_angular_acceleration_deg: [5, 5, 5]
# Not in the paper (see docs/control.md); listed so that `--set controller.params.<key>` reaches them.
dcm: {enabled: true, poles: [3.0, 4.0, 20.0], zmp_response_rate: 25.0, integral_limit: 0.05, max_zmp_modification: 0.10}
estimator: {alpha1: 10.0, alpha2: 25.0, gamma: 10.0, yaw: gyro}  # change 3: the base yaw from the gyro
joint_limits: {position_margin: 0.02, position_horizon: 0.1, velocity_horizon: 0.02, velocity_fraction: 1.0}
self_collision: {pairs: [], influence_distance: 0.08, safety_distance: 0.02, damping: 1.0, horizon: 0.02}
qp: {solver: auto, regularization: 1.0e-6, release_regularization: 1.0e3, max_iterations: 1000, time_limit_us: 0, time_limit_fraction: 0}  # budget: time_limit_us, or this fraction of the control period (0: none)
# transitions.centroidal_replan (issue 10.5): on, as TALOS's, with its DCM following the plan
# clock (dcm_follows_clock): with the pendulum alone the flat walk fell at 11.6 s (ideal plant; the
# re-planned DCM runs on through each hold, the late feet hover at the plan's floor height to the
# hold's 0.2 s timeout, and three strike early, 2-3 cm up). With the DCM held while the clock holds
# it finishes 0.33 cm off (0.59 with the plan-time reference). The weight shift keeps the
# plan-time reference in its scenario (docs/control.md, "JVRC-1's walk under the re-plan"); the
# entrance walk re-plans with the ZMP modification bounded at 0.20 m (docs/your_robot.md).
transitions: {ramp_time: 0.05, contact_force_threshold: 50.0, hand_contact_force_threshold: 50.0, max_phase_shift: 0.2, catch_up_time: 0.1, descent_speed: 0.0, measured_zmp_min_weight_fraction: 0.1, centroidal_replan: {enabled: true, dcm_time_constant: 0.3, max_zmp_shift: 0.10, zmp_smoothing_time: 0.02, height_bandwidth: 30.0, support_bound: false, support_margin: 0.01, dcm_follows_clock: true}}
safety: {decay_time: 0.2, joint_damping: 20.0}
measurement_check: {position_margin: 0.2, velocity_factor: 3.0, max_force: 1.0e4, max_torque: 2.0e3, max_acceleration: 200.0, max_angular_velocity: 30.0, max_time_step: 0.05}
torque_limit_fraction: 1.0
