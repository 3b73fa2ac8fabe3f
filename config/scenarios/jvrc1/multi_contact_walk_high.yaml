# config/scenarios/jvrc1/multi_contact_walk_low.yaml with the plates 0.10 m higher (z 0.90 m,
# config/worlds/jvrc1/guardrail_padded_high.yaml, config/plans/jvrc1_multi_contact_high.yaml):
# everything else as that scenario. EXPERIMENTAL — does not succeed. Why the plates move up: at
# 0.80 m the stance IK reaches the plates with nearly straight arms and, for the plan's start CoM,
# a twisted torso (WAIST_Y 0.38 rad, base yaw 30 mrad that the plan-yaw estimator does not see);
# the four-contact chain then moves the CoM forward at 0.016-0.052 m/s per unit joint-space speed
# (TALOS on its level plates: 0.10), and the CoM stays 2-9 cm behind the plan's lean. At 0.90 m
# the start is symmetric with bent elbows (0.083) and on the ideal plant the CoM follows the
# lean within 5 mm for 9 s; the palms then turn about the plate normal and slide.
# docs/control.md, "JVRC-1 on the 45° plates: the closed chain's CoM mobility".
# Two changes to the preset, from the palms' diagnosis (docs/control.md, "JVRC-1 on the 45°
# plates: what turns the palms"): (1) hands.local_cop.weight 1e4 (Table 2: 10): at 10 the QP puts
# each fingertip palm's CoP on its polygon's edge (2.4 of 2.45 cm) to buy torsion, which the
# fingertips cannot hold (the palm rolls onto its other edge); (2) issue 11.3's rows
# (qp.contact_consistency bounded_slack, contact_acceleration_bound 0.2; preset: tasks): the QP no
# longer buys CoM acceleration with contact accelerations the closed chain cannot make. Ideal plant: falls at 24.7 s instead of 11.8 s.
name: jvrc1_multi_contact_walk_high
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
