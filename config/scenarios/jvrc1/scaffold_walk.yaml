# The paper's 11-step walk (section 5.1 b) inside the narrow scaffold, on JVRC-1: its flat walk's
# plan and preset, friction (eq. 50) and compliant soles, in config/worlds/jvrc1/scaffold.yaml,
# which leaves 3.3 cm per side as the paper's scaffold left HRP-5P, guardrails at JVRC-1's elbows.
# Success: no fall, the plan finishes, the final CoM within 5 cm of the plan, and the arms met the
# guardrails.
# OPEN: JVRC-1 falls at 4.6 s (7.2 s on the ideal plant). The left elbow meets the left rail in the
# first weight transfer (1.7 s) and holds the body back; the DCM balance saturates its ZMP
# modification against the lag, and when the plan swings the body right the true DCM overshoots to
# -0.22 m against the plan's -0.10 m, into the right rail (docs/your_robot.md, "The collision walks
# on JVRC-1").
name: jvrc1_scaffold_walk
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/scaffold.yaml
controller:
  type: wbc
  preset: ../../controllers/jvrc1/bipedal.yaml   # Table 2 with 3 changes for JVRC-1
  plan: ../../plans/jvrc1/bipedal_walk.yaml
  params:
    # Eq. 13 anchored at touchdown, as in flat_walk.yaml (docs/your_robot.md).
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
  min_metrics: {unexpected_contacts: 1}
