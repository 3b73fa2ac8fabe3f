# The paper's 11-step walk (section 5.1 b) inside the narrow scaffold, on JVRC-1: its flat walk's
# plan and preset, friction (eq. 50) and compliant soles, in config/worlds/jvrc1/scaffold.yaml,
# which leaves 3.3 cm per side as the paper's scaffold left HRP-5P, guardrails at JVRC-1's elbows.
# Success: no fall, the plan finishes, the final CoM within 5 cm of the plan, and the arms met the
# guardrails. Two changes to the preset for this world, both from the diagnosis in
# docs/your_robot.md ("The collision walks on JVRC-1"), where JVRC-1 differs from TALOS: its
# elbow stays against the rail through a whole single support (0.82 s; TALOS's 0.49 s), pushing
# the 62 kg robot back by 32 N on average, 4.9 cm of ZMP; and it has a waist roll joint under a
# 26 kg upper body, which TALOS lacks.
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
    # 1. The posture task at kp 100, kd 20 (Table 2: 800, 200), but the waist at Table 2's (the
    #    paper: the chest cannot be given more compliance). Split into task shares, the QP's
    #    reference torque that holds the elbow on the rail is first the posture task's stiffness,
    #    then the chest and swing-foot tasks turning the chest with the arm. Softer arms alone
    #    fall at 9.9 s; the legs must yield too (measured, not explained).
    # 2. The angular-momentum task's weight at 500 (Table 2: 50): with the ZMP at the sole's edge
    #    the QP turns the base task (4000) against the chest task (1000) through the waist roll,
    #    the upper body as a flywheel: the waist rolls 0.7 rad and the robot falls (9.9 s).
    tasks:
      posture: {kp: 100, kd: 20, joint_gains: {"WAIST_*": {kp: 800, kd: 200}}}
      angular_momentum: {weight: 500}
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
