# The paper's 11-step walk on a flat floor (section 5.1 a) on JVRC-1: 0.25 m steps, 0.7 s single +
# 0.35 s double support, with the whole-body controller (JVRC-1 bipedal preset: Table 2, K = λ (diag(M) + rotor inertia), base yaw from the gyro),
# DCM balance, joint friction (eq. 50) and compliant soles. Success: no fall and the final CoM
# within 5 cm of the plan. What differs from TALOS's walk and why: docs/your_robot.md.
name: jvrc1_flat_walk
robot: ../../robots/jvrc1.yaml
world:
  type: flat
  floor_friction: 1.0
controller:
  type: wbc
  preset: ../../controllers/jvrc1/bipedal.yaml   # Table 2 with 3 changes for JVRC-1
  plan: ../../plans/jvrc1/bipedal_walk.yaml
  params:
    # Eq. 13 anchors the base on the soles' horizontal positions at touchdown, not on the plan's,
    # as TALOS's scaffold, entrance and uneven walks do. JVRC-1's swing foot lands late and 2-4 cm
    # off its plan at every step (the plan clock holds at each landing); with the plan's anchors
    # each landing moves the base estimate by as much, 3 cm by the end of the walk, and under
    # realistic sensing seed 1 falls at 9.25 s (docs/your_robot.md, "Realistic sensing on JVRC-1").
    estimator: {anchor: touchdown}
duration: 18.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [-0.036, 0.0]   # the soles' centres at x = 0, where the plan has them
  yaw_deg: 0.0
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria:
  max_tilt_deg: 15.0
  metrics: {final_com_error_xy: 0.05, plan_time_left: 0.0}
