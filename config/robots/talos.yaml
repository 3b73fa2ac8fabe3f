# TALOS (PAL Robotics), the robot mcid ships and uses by default.
# Facts the URDF does not carry, shared by the plant (bullet_sim) and the controller (control).
name: talos
urdf: ../../data/robots/talos/talos_wbc.urdf

# PAL's default locomotion posture (talos_description default_configuration_locomotion.yaml);
# joints not listed are at 0. With it the soles touch a z = 0 floor at this base height.
default_base_height: 1.0274
default_posture:
  leg_left_3_joint: -0.4
  leg_left_4_joint: 0.8
  leg_left_5_joint: -0.4
  leg_right_3_joint: -0.4
  leg_right_4_joint: 0.8
  leg_right_5_joint: -0.4
  arm_left_1_joint: 0.3
  arm_left_2_joint: 0.4
  arm_left_3_joint: -0.5
  arm_left_4_joint: -1.5
  arm_right_1_joint: -0.3
  arm_right_2_joint: -0.4
  arm_right_3_joint: 0.5
  arm_right_4_joint: -1.5

# Waist IMU, as on HRP-5P (TALOS's own IMU is imu_link on the chest).
imu:
  frame: base_link

# Contact surfaces: frame z = normal into the robot; vertices CCW seen from +z (m).
surfaces:
  - name: left_sole          # PAL's 0.20 x 0.10 m support polygon
    frame: left_sole_link
    vertices: [[0.10, 0.05], [-0.10, 0.05], [-0.10, -0.05], [0.10, -0.05]]
    friction: 0.7
  - name: right_sole
    frame: right_sole_link
    vertices: [[0.10, 0.05], [-0.10, 0.05], [-0.10, -0.05], [0.10, -0.05]]
    friction: 0.7
  - name: left_palm          # distal face of the hand box, 0.108 x 0.170 m
    kind: hand               # foot (default) or hand: which controller parameters apply
    frame: left_palm_link
    vertices: [[0.05, 0.08], [-0.05, 0.08], [-0.05, -0.08], [0.05, -0.08]]
    friction: 0.7
  - name: right_palm
    kind: hand
    frame: right_palm_link
    vertices: [[0.05, 0.08], [-0.05, 0.08], [-0.05, -0.08], [0.05, -0.08]]
    friction: 0.7

# 6-axis F/T sensors: ankles (at the ankle-roll link origin) and wrists.
force_sensors:
  - {name: left_ankle_ft, frame: leg_left_6_link, surface: left_sole}
  - {name: right_ankle_ft, frame: leg_right_6_link, surface: right_sole}
  - {name: left_wrist_ft, frame: wrist_left_ft_link, surface: left_palm}
  - {name: right_wrist_ft, frame: wrist_right_ft_link, surface: right_palm}

# What TALOS's sensors report, as the Bullet plant synthesises them. Every scenario uses these
# unless it says `sensors: ideal`. Sources and derivations: docs/bullet_sim.md, "Sensors".
sensors:
  ft_weight_compensation: true
  noise_scale: 1.0                # multiplies every std and bias below (campaign noise levels)
  encoders:
    resolution: 1.1984e-5         # rad: a 19-bit absolute encoder on the joint output, 2π / 2^19
    position_std: 0.0
    velocity_from: encoders       # backward differences of the counts, as a joint driver does,
    velocity_cutoff_hz: 100.0     # through a first-order low-pass (1.6 ms of lag)
    velocity_std: 0.0
  force_torque:                   # per axis; biases drawn once per run in [-b, b]
    force_std: 1.2                # N    ankles: ATI Mini58 SI-2800-120 class
    torque_std: 0.032             # N·m
    force_bias: 4.0               # N    0.1 % of full scale (zero drift after taring)
    torque_bias: 0.12             # N·m
    sensors:
      left_wrist_ft: {force_std: 0.25, torque_std: 0.0053, force_bias: 0.6, torque_bias: 0.02}   # Mini45 SI-580-20 class
      right_wrist_ft: {force_std: 0.25, torque_std: 0.0053, force_bias: 0.6, torque_bias: 0.02}
  imu:                            # waist IMU sampled at 1 kHz
    gyro_std: 1.95e-3             # rad/s: 0.005 °/s/√Hz over 500 Hz
    gyro_bias: 7.0e-4             # rad/s: ±0.04 °/s
    accelerometer_std: 0.042      # m/s²: 190 µg/√Hz over 500 Hz
    accelerometer_bias: 0.049     # m/s²: ±5 mg
    orientation_std: 0.0          # the whole-body controller estimates tilt from gyro and accelerometer

# How the Bullet plant simulates TALOS (read by mcid::config::loadPlantConfig; docs/bullet_sim.md).
plant:
  joint_friction:
    enabled: true
    # Table 1 of the paper (eq. 50), on every joint rated 50 N·m or more.
    default: {static: 5.0, kinetic: 0.3, viscous: 4.0, breakaway_velocity: 0.05}
    # The paper's values come from HRP-5P's wrist. TALOS's wrists and head are rated 4-20 N·m, where
    # 5 N·m of stiction would take 25-125 % of the rating: below 50 N·m the three torques scale with
    # effort / 50 N·m, so stiction stays at 10 % of the rating (breakaway velocity unchanged).
    overrides:
      arm_left_5_joint: {static: 2.0, kinetic: 0.12, viscous: 1.6}     # 20 N·m
      arm_right_5_joint: {static: 2.0, kinetic: 0.12, viscous: 1.6}
      arm_left_6_joint: {static: 0.8, kinetic: 0.048, viscous: 0.64}   # 8 N·m
      arm_right_6_joint: {static: 0.8, kinetic: 0.048, viscous: 0.64}
      arm_left_7_joint: {static: 0.8, kinetic: 0.048, viscous: 0.64}
      arm_right_7_joint: {static: 0.8, kinetic: 0.048, viscous: 0.64}
      head_1_joint: {static: 0.8, kinetic: 0.048, viscous: 0.64}       # 8 N·m
      head_2_joint: {static: 0.4, kinetic: 0.024, viscous: 0.32}       # 4 N·m
  # "Rubber bush" soles and palms: spring-damper per contact point (stiffness 0 = rigid).
  contact:
    left_sole: {stiffness: 1.0e5, damping: 2.0e3}
    right_sole: {stiffness: 1.0e5, damping: 2.0e3}
    left_palm: {stiffness: 1.0e5, damping: 2.0e3}
    right_palm: {stiffness: 1.0e5, damping: 2.0e3}
  link_friction: 1.0
  solver_iterations: 10
  # A command computed in control tick k acts from tick k + 1 (EtherCAT: sent at the end of the
  # cycle, applied by the drives in the next one). 0-2 is the configurable range of interest.
  actuation_latency_ticks: 1
  # The robot differs from its URDF (seeded per run, ±): each link's mass, CoM (as a fraction of
  # its radius of gyration) and inertia. docs/bullet_sim.md, "Model error".
  model_error: {mass: 0.05, com: 0.05, inertia: 0.10}
