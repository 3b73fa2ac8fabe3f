# DIAGNOSIS ONLY, not a robot: config/scenarios/jvrc1/multi_contact_walk_high.yaml (keep the two in
# step) with Table 1's joint friction (eq. 50) off in the arms' 14 joints, the legs' and the
# torso's kept. With it the fingertip palms carry what the QP plans (torsion within 0.01 N·m,
# CoP within 2 mm, no turn), which isolates the arms' friction as what turns them
# (docs/control.md, "JVRC-1 on the 45° plates: what turns the palms";
# MultiContactWalkSlow.JvrcPalmTorsionIsTheWristYawFriction).
name: jvrc1_multi_contact_walk_high_arm_friction_off
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail_padded_high.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    # Issue 10.5's centroidal re-plan off, as in JVRC-1's presets: TALOS's multi-contact preset
    # (used here) re-plans since session 7, and with it multi_contact_walk_high.yaml falls at
    # 19.3 s instead of 24.7 s on the ideal plant (not diagnosed; docs/control.md).
    transitions: {centroidal_replan: {enabled: false}}
    tasks:
      base: {orientation: start}
      chest: {orientation: start, frame: WAIST_R_S}   # JVRC-1's chest link
      hands: {local_cop: {weight: 1.0e4}}   # change (1) above
    qp: {contact_consistency: bounded_slack, contact_acceleration_bound: 0.2}   # change (2) above
  plan: ../../plans/jvrc1_multi_contact_high.yaml
  plan_first_phase: 1
duration: 34.0   # the plan from its second phase: 33.5 s
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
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
plant:
  joint_friction:
    overrides:   # the arms: no friction
      L_SHOULDER_P: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      L_SHOULDER_R: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      L_SHOULDER_Y: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      L_ELBOW_P: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      L_ELBOW_Y: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      L_WRIST_R: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      L_WRIST_Y: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_SHOULDER_P: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_SHOULDER_R: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_SHOULDER_Y: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_ELBOW_P: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_ELBOW_Y: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_WRIST_R: {static: 0.0, kinetic: 0.0, viscous: 0.0}
      R_WRIST_Y: {static: 0.0, kinetic: 0.0, viscous: 0.0}
