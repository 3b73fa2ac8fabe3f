# The paper's 11-step walk (section 5.1 c) over the rough uneven floor (1 cm tiles) and through
# the narrow entrance of a scaffold: the flat walk's plan, the bipedal preset, friction (eq. 50)
# and compliant soles, in config/worlds/entrance.yaml, which leaves 2.5 cm per side as the paper's
# entrance left HRP-5P's shoulders. TALOS walks with its arms hanging (arm_*_2 +-0.01 rad, the
# joints' lower limit): 0.7752 m wide at its upper arms, just below the shoulders (`mcid
# clearance` on this file); the sway of the walk makes them hit the posts (the paper's Figures 5
# and 6 a). Success: no fall, the plan finishes, the final CoM within 5 cm of the plan, and the
# frame was hit.
name: entrance_walk
robot: ../robots/talos.yaml
world: ../worlds/entrance.yaml
controller:
  type: wbc
  preset: bipedal
  plan: ../plans/bipedal_walk.yaml
  params:
    # The yaw from the gyro, as in uneven_walk.yaml (eq. 13 anchored at touchdown is the
    # preset's): with the paper's estimator the post hits turn the robot by 5 deg unseen and it
    # falls at 10.5 s (docs/control.md, "The entrance walk").
    estimator: {yaw: gyro}
    # The preset's re-plan with its DCM following the plan clock (issue 10.5, docs/control.md
    # "The entrance walk under the re-plan"): the clock holds at nearly every landing on the
    # tiles, and the pendulum alone runs on through each hold, so the body met the right post a
    # plan phase early and the next left landing went 3.5 cm inward (7 of 17 initial yaws
    # finish). With the DCM held while the clock holds, 17 of 17 finish (the plan-time
    # reference: 15 of 17).
    transitions: {centroidal_replan: {dcm_follows_clock: true}}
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
  posture: {arm_left_2_joint: 0.01, arm_right_2_joint: -0.01}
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
