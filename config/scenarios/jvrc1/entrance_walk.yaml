# The paper's 11-step walk (section 5.1 c) over the rough uneven floor (1 cm tiles) and through
# the narrow entrance of a scaffold, on JVRC-1: its flat walk's plan and preset, friction (eq. 50)
# and compliant soles, in config/worlds/jvrc1/entrance.yaml, which leaves 2.5 cm per side as the
# paper's entrance left HRP-5P's shoulders. JVRC-1 walks with its arms hanging (SHOULDER_R 0),
# widest at its shoulders, 0.595 m (`mcid clearance` on this file); the sway of the walk makes the
# shoulders and an elbow hit the posts (the paper's Figures 5 and 6 a). Success: no fall, the
# plan finishes, the final CoM within 5 cm of the plan, and the frame was hit.
# Measured (realistic sensing): seed 1 finishes 0.70 cm from the plan, the shoulders and the right
# elbow on the posts from 10.0 s; seeds 1-10: 8 finish, 2 and 7 fall at 11.7 and 13.1 s
# (docs/your_robot.md, "The collision walks on JVRC-1").
name: jvrc1_entrance_walk
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/entrance.yaml
controller:
  type: wbc
  preset: ../../controllers/jvrc1/bipedal.yaml   # Table 2 with 3 changes for JVRC-1
  plan: ../../plans/jvrc1/bipedal_walk.yaml
  params:
    # Eq. 13 anchored at touchdown, as in flat_walk.yaml (docs/your_robot.md).
    estimator: {anchor: touchdown}
    # A late landing keeps descending while the plan clock holds, as in TALOS's uneven walks
    # (config/scenarios/uneven_walk.yaml): without it JVRC-1 falls on the tiles at 8.9 s,
    # before it reaches the entrance.
    transitions: {descent_speed: 0.1}
    # The preset's centroidal re-plan (issue 10.5), with the DCM balance's ZMP modification
    # bounded at 0.20 m instead of the preset's 0.10 m (a bound of ours: eq. 34 has none).
    # JVRC-1's soles sit 0.19 m apart, so 0.10 m cannot move the reference ZMP from the sole
    # taking the load to the other one. After the left shoulder's hit on its post in the transfer
    # to the left foot (10.8 s, 14 N·s) the modification sat at that bound, the right foot lifted
    # with the DCM 1-5 cm outside the left sole, and seeds 1-10 all fell (plan-time reference: 6 of
    # 10 finish). At 0.20 m, 8 of 10 finish with either reference (docs/your_robot.md, "The
    # entrance walk under the re-plan").
    dcm: {max_zmp_modification: 0.20}
duration: 18.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [-0.036, 0.0]   # the soles' centres at x = 0, where the plan has them
  yaw_deg: 0.0
  posture: {L_SHOULDER_R: 0.0, R_SHOULDER_R: 0.0}   # the arms hanging: the shoulders are the widest
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria:
  max_tilt_deg: 15.0
  metrics: {final_com_error_xy: 0.05, plan_time_left: 0.0}
  min_metrics: {unexpected_contacts: 1}
