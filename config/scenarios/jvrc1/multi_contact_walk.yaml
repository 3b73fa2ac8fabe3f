# Section 5.2's multi-contact locomotion on JVRC-1 (issue 11's done-when on the second robot:
# TALOS's 8 N·m wrists cannot carry the 45° plates, docs/control.md "Section 5.2 on the 45° plates"):
# sideways along the guardrail with both palms on plates slanted at 45°, LF → LH → RH → RF three
# times, 2.5 s cycles of 1.0 s quadruple then 1.5 s triple support, Table 3's ratios
# (config/plans/jvrc1_multi_contact_high_walk075.yaml, by planning/scripts/multi_contact_plan.py),
# the multi-contact preset (Table 2, K = 20 diag(M), section 5's anti-windup), Table 1's joint
# friction, compliant soles and palms, the robot config's sensor noise, latency and model error.
# It starts from the quadruple-support stance (the plan's first phase, the hands' reach, is skipped).
# What is adapted to JVRC-1, each from a measured diagnosis (docs/control.md, "Section 5.2 on the
# 45° plates, per phase" and "JVRC-1 on the 45° plates (session 8)"):
# - the scenario: the plates at 0.90 m instead of 0.80 m (multi_contact_walk_low.yaml): at 0.80 m
#   the four-contact chain nearly locks the CoM's forward lean (CoM mobility 0.041 against 0.082),
#   and rubber-padded (mu 1.2, in the world and the plan's palm pyramids): a vertical palm force on
#   a 45° plate is on the edge of a mu = 1 cone;
# (1) JVRC-1's drives' reflected rotor inertia ON (the robot config's `armature:`, AIST's values;
#     the robot config ships it off until every JVRC-1 scenario holds with it) and the plant's
#     solver at the 50 iterations the rotor rows need (docs/your_robot.md, "Rotor inertia"):
#     without the rotors Table 1's wrist stiction freezes the hands' swings
#     (JvrcWristsStickInTheHandsSwings) and this walk falls at 12.5 s (ideal plant) / 11.6 s;
# (2) issue 11.3's prioritised solve (qp.contact_consistency hierarchical; the preset: tasks;
#     multi_contact_walk_high.yaml: bounded_slack 0.2): the held contacts' pose and admittance
#     tasks first, the rest with their accelerations kept. With the rows of bounded_slack the
#     palm carrying 0.30 alone turns 1.3-1.9 rad about the plate normal (its F/T CoP on one
#     fingertip, 3.5 cm off the wrist yaw axis, the along-slope friction force's lever swings the
#     hand about that axis) and slides 4-20 cm down the plate; first in the prioritised solve, the
#     palms turn <= 0.1 rad and the walk finishes;
# (3) the hands' local CoP at 1e4 (Table 2: 10), as multi_contact_walk_high.yaml: at 10 the QP
#     puts a fingertip palm's CoP on its polygon's edge (JvrcPalmTorsionIsTheWristYawFriction).
# Session 9, against the palms' creep (docs/control.md, "JVRC-1's 45° walk: where the palms'
# creep comes from"): a held palm's pose task pulls it towards its placement as the estimate sees
# it, and the estimate is off at the palms by the tilt observer's accelerometer bias and the base's
# unobserved yaw: 3-15 mm, into, out of or along the plate, which the pose task (kp 1000) turns into
# normal and lateral forces the QP did not plan; a palm at 0.83 of its friction cone then slides.
# (4) the base yaw from the gyro (estimator.yaw gyro; the paper's, and the preset's, is the plan's
#     yaw): the plan's yaw hides the base's true yaw of -2...-16 mrad, 7 mm of lateral error at the
#     palms 0.44 m ahead of the base; the gyro's bias drifts <= 0.7 mrad/s instead;
# (5) the hands' force admittance gain in the plate's frame (eq. 42's diagonal K_p): 0.5 along
#     the normal (Table 2: 0.05), 0.05 along the plate (tangential_force_scale 0.1): the normal
#     force error then outweighs the pose task's pull on the palm off (or into) its plate; an
#     isotropic 0.5 also moves the palm along the plate for a vertical force error (x10 isotropic:
#     palms 8.8 / 13.8 mm), and x20 isotropic falls at 0.35 s;
# (6) the plan walking with the CoM 5 cm lower (jvrc1_multi_contact_high_walk075.yaml, the
#     plan's --walk-com-height 0.75): at the stance's height LF's 0.15 m outward step ends 2 cm
#     above the floor (the leg at its reach), and its sole is ramped in while still descending.
# Session 10: (7) issue 10.5's centroidal re-plan (the preset keeps the plan-time reference) with
#     the ZMP modification bounded at 0.20 m (the preset: 0.10 m), below.
# Outcome and its tests: docs/control.md and the README's JVRC-1 table
# (MultiContactWalkSlow.JvrcWalksOnThe45DegreePlates and the tests next to it).
name: jvrc1_multi_contact_walk
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail_padded_high.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    # Issue 10.5's centroidal re-plan, its DCM following the clock (the plan clock holds 1.8 s over
    # the walk), with the DCM balance's ZMP modification bounded at 0.20 m, as in the entrance walk
    # (jvrc1/entrance_walk.yaml: the soles sit 0.19 m apart). At the preset's 0.10 m seed 5 fell at
    # 18.2 s with the modification at its bound through the quadruple support before (seeds 1-4 and
    # 6 finished); at 0.20 m seeds 1-6 all meet the criteria (docs/control.md, "JVRC-1's 45° walk
    # under the re-plan"). The variants of this walk keep the plan-time reference they were
    # measured with.
    transitions: {centroidal_replan: {enabled: true, dcm_follows_clock: true}}
    dcm: {max_zmp_modification: 0.20}
    tasks:
      base: {orientation: start}
      chest: {orientation: start, frame: WAIST_R_S}   # JVRC-1's chest link
      hands:
        local_cop: {weight: 1.0e4}   # change (3) above
        admittance: {force: {kp: 0.5}, tangential_force_scale: 0.1}   # change (5) above
    qp: {contact_consistency: hierarchical}   # change (2) above
    estimator: {yaw: gyro}   # change (4) above
  plan: ../../plans/jvrc1_multi_contact_high_walk075.yaml   # change (6) above
  plan_first_phase: 1
duration: 36.0   # the plan from its second phase: 33.5 s, and the plan clock's holds (1.4 s, seed 1)
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
armature: {enabled: true}          # change (1) above
plant: {solver_iterations: 50}     # what the rotor rows need (docs/your_robot.md)
initial_state:
  base_xy: [-0.036, 0.0]   # the soles' centres at x = 0
  posture: {L_SHOULDER_P: -0.5, R_SHOULDER_P: -0.5, L_ELBOW_P: -0.25, R_ELBOW_P: -0.25}
  surface_poses:
    - {surface: left_palm, position: [0.40, 0.23, 0.90], rpy: [0, -0.785398163397, 0]}
    - {surface: right_palm, position: [0.40, -0.23, 0.90], rpy: [0, -0.785398163397, 0]}
  com_xy: [0.08, 0.0]   # the plan's CoM with the hands placed; reached symmetric (WAIST_Y 0, base yaw 0)
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
