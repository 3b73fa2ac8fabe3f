# The paper's 11-step walk on a flat floor (section 5.1 a): 0.25 m steps, 0.7 s single + 0.35 s
# double support, with the whole-body controller (bipedal preset), DCM balance, joint friction
# (eq. 50) and compliant soles. Success: no fall and the final CoM within 5 cm of the plan.
name: flat_walk
robot: ../robots/talos.yaml
world:
  type: flat
  floor_friction: 1.0
controller:
  type: wbc
  preset: bipedal
  plan: ../plans/bipedal_walk.yaml
  params:
    # Swing-foot tracking (issue 12.7; docs/control.md, "Swing-foot tracking on the flat walk").
    # With the preset alone the swing foot trails its plan by 3.1-3.8 cm and lands pitched
    # 0.2-0.3 rad toe-up, 0.2 rad off its plan. Measured split of the trail: 1.1-1.4 cm is the
    # plant not doing what the QP planned (Table 1's friction, which only the integral term
    # absorbs, and eq. 28's epsilon, pinned by eq. 27's base angular bound, scales that term away:
    # the swing ankle sticks, hence the pitch), 1.6-2.4 cm the QP not planning what the swing
    # task asked (the posture task's damping, weight 10 on every leg joint, outweighs the swing
    # task at 3000). Two changes, one per cause:
    # - eq. 27's bound sized to TALOS as in scaffold_walk.yaml (25 deg/s^2, the paper's 5 give
    #   TALOS 1.4-1.7 N.m of base angular integral term against the 5-8 N.m the friction needs);
    # - the feet's pose task with Table 2's multi-contact column (1000, 100, weight 10000)
    #   instead of the bipedal one (500, 50, 3000).
    # Then: trail 0.8-1.1 cm, heel-strike pitch within 0.023 rad of the plan, landings on time.
    anti_windup: {max_base_angular_acceleration_deg: [25, 25, 25]}
    tasks: {feet: {pose: {kp: 1000, kd: 100, weight: 10000}}}
duration: 18.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [0.0, 0.0]
  yaw_deg: 0.0
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria:
  max_tilt_deg: 15.0
  metrics: {final_com_error_xy: 0.05, plan_time_left: 0.0}
