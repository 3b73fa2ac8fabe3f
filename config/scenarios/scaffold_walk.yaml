# The paper's 11-step walk (section 5.1 b) inside the narrow scaffold: the flat walk's plan, the
# bipedal preset, friction (eq. 50) and compliant soles, in config/worlds/scaffold.yaml, which
# leaves 3.3 cm per side as the paper's scaffold left HRP-5P. TALOS walks with its arms brought in
# (arm_*_2 +-0.1 rad: 0.8323 m at the guardrails' height, `mcid clearance` on this file); the
# sway of the walk makes them hit the guardrails (the paper's Figure 4). Success: no fall, the
# plan finishes, the final CoM within 5 cm of the plan, and the arms did meet the guardrails.
# Measured (realistic sensing, the default of `mcid run`): succeeds on 6 of 6 runs with 0 to
# +-0.01 deg of initial yaw, final CoM 0.3-0.5 cm from the plan, 13-17 arm-guardrail contact
# episodes from 1.6 s (test_collision_walks_slow; docs/control.md, "The scaffold walk").
name: scaffold_walk
robot: ../robots/talos.yaml
world: ../worlds/scaffold.yaml
controller:
  type: wbc
  preset: bipedal
  plan: ../plans/bipedal_walk.yaml
  params:
    # Eq. 13 anchored at touchdown (the preset's since issue 10.5) matters here most: after an
    # arm hits a guardrail the swing foot lands 2-5 cm off its plan, and with the paper's planned
    # anchors the base estimate jumps by as much at each such touchdown (17 cm sideways by 11 s,
    # and a fall; docs/control.md, "Where the walks fail").
    # The base yaw from the gyro, as in uneven_walk.yaml and entrance_walk.yaml: the hits turn
    # the robot, which the plan's yaw does not see (3 of 6 perturbed runs finish, 1 of 6 with it).
    estimator: {yaw: gyro}
    # Eq. 27's bound on the base's angular integral term, sized to TALOS in Bullet: with the
    # paper's 5 deg/s^2 it is 1.4-1.7 N.m, below the 7-8 N.m (median) of unmodelled wrench that
    # the joints' friction puts on the base, so the base's angular rows set eq. 28's epsilon on
    # almost every tick and scale the joints' integral terms away with them: the swing ankle
    # sticks in its stiction, the foot pitches -0.3 rad at heel strike, the heel lands early
    # and the plan clock catches up at 2.4x, which the CoM reference does not follow (falls in
    # 6 of 6 runs). 25 deg/s^2 puts the bound at that median (docs/control.md, "The scaffold
    # walk": heel-strike pitch within 0.06 rad of flat, no catch-up, 6 of 6 runs succeed).
    anti_windup: {max_base_angular_acceleration_deg: [25, 25, 25]}
    # The flat walk's feet (issue 12.7, flat_walk.yaml): with them and the preset's centroidal
    # re-plan the walk ends 0.2-0.3 cm from its plan at 4 initial yaws, against 0.3-0.4 cm with
    # the preset's feet (docs/control.md, "The centroidal reference under the plan clock").
    tasks: {feet: {pose: {kp: 1000, kd: 100, weight: 10000}}}
    # The paper's self-collision constraint (section 3.3.4) for the pairs these walks bring close:
    # an arm pushed in by a guardrail or a post must not hit the torso or a leg.
    self_collision:
      pairs: [[arm_left_3_link, torso_2_link],
              [arm_left_3_link, base_link],
              [arm_left_4_link, torso_2_link],
              [arm_left_4_link, base_link],
              [arm_left_5_link, torso_2_link],
              [arm_left_5_link, base_link],
              [arm_left_5_link, leg_left_1_link],
              [arm_left_7_link, leg_left_3_link],
              [arm_right_3_link, torso_2_link],
              [arm_right_3_link, base_link],
              [arm_right_4_link, torso_2_link],
              [arm_right_4_link, base_link],
              [arm_right_5_link, torso_2_link],
              [arm_right_5_link, base_link],
              [arm_right_5_link, leg_right_1_link],
              [arm_right_7_link, leg_right_3_link]]
duration: 18.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [0.0, 0.0]
  yaw_deg: 0.0
  posture: {arm_left_2_joint: 0.1, arm_right_2_joint: -0.1}
# The plant collides the arms with the base and the hip; TALOS's torso and thigh boxes (bounding
# boxes of their meshes) already overlap the elbows', forearms' and hands' boxes at this posture
# (the plant refuses overlapping pairs), so those pairs are the controller's only: its capsules
# are apart.
self_collision_pairs: [[arm_left_3_link, base_link], [arm_left_5_link, leg_left_1_link], [arm_left_7_link, base_link],
                       [arm_right_3_link, base_link], [arm_right_5_link, leg_right_1_link], [arm_right_7_link, base_link]]
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria:
  max_tilt_deg: 15.0
  metrics: {final_com_error_xy: 0.05, plan_time_left: 0.0}
  min_metrics: {unexpected_contacts: 1}
