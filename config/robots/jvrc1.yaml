# JVRC-1 (AIST / CNRS-AIST JRL, BSD-2-Clause): mcid's second robot, an HRP-family humanoid of
# 62.4 kg with F/T sensors at the ankles and wrists. Facts the URDF does not carry, shared by the
# plant (bullet_sim) and the controller (control). How each key was found: docs/your_robot.md.
name: jvrc1
# The upstream URDF with the fingers fixed and sole/palm frames added (data/robots/jvrc1/README.md).
urdf: ../../data/robots/jvrc1/urdf/jvrc1_wbc.urdf

# package://jvrc_description/ is the robot's folder (found by the default search too; explicit here).
# Collision meshes use the ready convex hulls shipped with the robot (one per COLLADA mesh, same
# frame); without collision_hulls the plant takes the hull of each mesh's vertices (the same hull:
# tests/model/test_mesh.cpp).
meshes:
  packages: {jvrc_description: ../../data/robots/jvrc1}
  collision_hulls: '../../data/robots/jvrc1/convex/jvrc1/{stem}-ch.txt'

# Half-sitting, from the stance IK (no table ships with the URDF): base upright at 0.82 m, soles
# flat on a z = 0 floor under the hips, the CoM (0.858 m high) over the soles' centres; knees at
# 0.79 rad as TALOS's 0.8. Arms chosen: shoulders rolled out 0.17 rad and elbows bent 0.52 rad,
# hands clear of the thighs. The soles' centres are 0.036 m ahead of the base frame; joints not
# listed are at 0.
default_base_height: 0.82
default_posture:
  L_HIP_P: -0.359909
  L_KNEE: 0.790190
  L_ANKLE_P: -0.430281
  R_HIP_P: -0.359909
  R_KNEE: 0.790190
  R_ANKLE_P: -0.430281
  L_SHOULDER_R: 0.17
  L_ELBOW_P: -0.52
  R_SHOULDER_R: -0.17
  R_ELBOW_P: -0.52

# The drives' reflected rotor inertia (kg·m²), in the controller's model (M + diag(Ia)) and in the
# plant (docs/your_robot.md). Source: AIST's MuJoCo model of JVRC-1, github.com/isri-aist/
# jvrc_mj_description, xml/jvrc1.xml (BSD-2-Clause), each joint's `armature`; both sides equal.
# The fingers' (0.004-0.032) do not apply: mcid's JVRC-1 has its fingers fixed.
# OFF (enabled: false) until every JVRC-1 scenario is re-measured with it (open, issue 16;
# docs/your_robot.md, "Rotor inertia"): with it the entrance walk falls at 12.3-12.8 s (seeds 1-4)
# and the plant needs plant.solver_iterations 50. Diagnosis runs: --set armature.enabled=true.
armature:
  enabled: false
  default: 0.0
  joints:
    L_HIP_P: 0.1925
    L_HIP_R: 0.1813
    L_HIP_Y: 0.1237
    L_KNEE: 0.1305
    L_ANKLE_R: 0.0653
    L_ANKLE_P: 0.1337
    R_HIP_P: 0.1925
    R_HIP_R: 0.1813
    R_HIP_Y: 0.1237
    R_KNEE: 0.1305
    R_ANKLE_R: 0.0653
    R_ANKLE_P: 0.1337
    WAIST_Y: 0.1221
    WAIST_P: 0.1813
    WAIST_R: 0.1054
    NECK_Y: 0.0567
    NECK_R: 0.0596
    NECK_P: 0.0596
    L_SHOULDER_P: 0.1210
    L_SHOULDER_R: 0.1210
    L_SHOULDER_Y: 0.1231
    L_ELBOW_P: 0.1054
    L_ELBOW_Y: 0.1240
    L_WRIST_R: 0.0876
    L_WRIST_Y: 0.1240
    R_SHOULDER_P: 0.1210
    R_SHOULDER_R: 0.1210
    R_SHOULDER_Y: 0.1231
    R_ELBOW_P: 0.1054
    R_ELBOW_Y: 0.1240
    R_WRIST_R: 0.0876
    R_WRIST_Y: 0.1240

# Waist IMU, as on HRP-5P: the URDF's accelerometer and gyrometer frames are on the pelvis.
imu:
  frame: gsensor

# Contact surfaces: frame z = normal into the robot; vertices CCW seen from +z (m).
surfaces:
  - name: left_sole          # RSDF LeftFoot: 0.20 x 0.08 m
    frame: l_sole
    vertices: [[0.10, 0.04], [-0.10, 0.04], [-0.10, -0.04], [0.10, -0.04]]
    friction: 0.7
  - name: right_sole         # RSDF RightFoot
    frame: r_sole
    vertices: [[0.10, 0.04], [-0.10, 0.04], [-0.10, -0.04], [0.10, -0.04]]
    friction: 0.7
  # Palms: the fingertips of the fixed (straight) gripper, 0.165 m beyond the wrist along the
  # forearm, z back into the hand. The polygon spans the three fingertip edges: the thumb's
  # (2 cm wide) on one side, the index's and little finger's (7 cm across) on the other.
  - name: left_palm
    kind: hand
    frame: l_palm
    vertices: [[0.035, 0.0245], [-0.035, 0.0245], [-0.01, -0.0245], [0.01, -0.0245]]
    friction: 0.7
  - name: right_palm
    kind: hand
    frame: r_palm
    vertices: [[0.01, 0.0245], [-0.01, 0.0245], [-0.035, -0.0245], [0.035, -0.0245]]
    friction: 0.7

# 6-axis F/T sensors: the URDF's ankle (lfsensor, rfsensor) and wrist (lhsensor, rhsensor) frames.
force_sensors:
  - {name: left_ankle_ft, frame: lfsensor, surface: left_sole}
  - {name: right_ankle_ft, frame: rfsensor, surface: right_sole}
  - {name: left_wrist_ft, frame: lhsensor, surface: left_palm}
  - {name: right_wrist_ft, frame: rhsensor, surface: right_palm}

# What JVRC-1's sensors report, as the Bullet plant synthesises them. Every scenario uses these
# unless it says `sensors: ideal`. JVRC-1 is a virtual robot (no datasheets of its own): it gets
# the sensor classes TALOS's figures come from, each checked against JVRC-1's loads. Sources and
# derivations: docs/bullet_sim.md, "Sensors"; the JVRC-1 check: docs/your_robot.md.
sensors:
  ft_weight_compensation: true
  noise_scale: 1.0
  encoders:
    resolution: 1.1984e-5         # rad: a 19-bit absolute encoder on the joint output, 2π / 2^19
    position_std: 0.0
    velocity_from: encoders       # backward differences of the counts through a first-order
    velocity_cutoff_hz: 100.0     # low-pass, as a joint driver does (1.6 ms of lag)
    velocity_std: 0.0
  force_torque:                   # per axis; biases drawn once per run in [-b, b]
    force_std: 1.2                # N    ankles: ATI Mini58 SI-2800-120 class (±2800 N F_xy, ±6800 N F_z,
    torque_std: 0.032             # N·m  ±120 N·m: 62.4 kg on one foot is 612 N, 9 % of F_z's range)
    force_bias: 4.0               # N    0.1 % of full scale (zero drift after taring)
    torque_bias: 0.12             # N·m
    sensors:                      # wrists: Mini45 SI-580-20 class (±580 N, ±20 N·m)
      left_wrist_ft: {force_std: 0.25, torque_std: 0.0053, force_bias: 0.6, torque_bias: 0.02}
      right_wrist_ft: {force_std: 0.25, torque_std: 0.0053, force_bias: 0.6, torque_bias: 0.02}
  imu:                            # waist IMU (gsensor) sampled at 1 kHz: 3DM-GX5-25 / x-IMU3 class
    gyro_std: 1.95e-3             # rad/s: 0.005 °/s/√Hz over 500 Hz
    gyro_bias: 7.0e-4             # rad/s: ±0.04 °/s
    accelerometer_std: 0.042      # m/s²: 190 µg/√Hz over 500 Hz
    accelerometer_bias: 0.049     # m/s²: ±5 mg
    orientation_std: 0.0          # the whole-body controller estimates tilt from gyro and accelerometer

# How the Bullet plant simulates JVRC-1 (read by mcid::config::loadPlantConfig; docs/bullet_sim.md).
plant:
  joint_friction:
    enabled: true
    # Table 1 of the paper (eq. 50). Every JVRC-1 joint is rated 100 N·m (the URDF's placeholder
    # rating), above the 50 N·m from which TALOS keeps Table 1 unscaled: the same values apply to
    # every joint, stiction at 5 % of the rating. No overrides.
    default: {static: 5.0, kinetic: 0.3, viscous: 4.0, breakaway_velocity: 0.05}
  # "Rubber bush" soles and palms, as TALOS's: spring-damper per contact point.
  contact:
    left_sole: {stiffness: 1.0e5, damping: 2.0e3}
    right_sole: {stiffness: 1.0e5, damping: 2.0e3}
    left_palm: {stiffness: 1.0e5, damping: 2.0e3}
    right_palm: {stiffness: 1.0e5, damping: 2.0e3}
  link_friction: 1.0
  solver_iterations: 10
  # As TALOS's (docs/bullet_sim.md): a command computed in tick k acts from tick k + 1, and the
  # plant's links differ from the URDF the controller uses (seeded per run, ±).
  actuation_latency_ticks: 1
  model_error: {mass: 0.05, com: 0.05, inertia: 0.10}
