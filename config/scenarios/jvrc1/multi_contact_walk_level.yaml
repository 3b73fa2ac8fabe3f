# EXPERIMENTAL. JVRC-1's analogue of config/scenarios/multi_contact_walk_level.yaml: section 5.2's
# sideways walk with the palms on level plates at 0.80 m (config/worlds/jvrc1/guardrail_level.yaml,
# config/plans/jvrc1_multi_contact_level.yaml), LF → LH → RH → RF three times, 2.5 s cycles,
# Table 3's ratios, the JVRC-1 multi-contact preset, Table 1's joint friction, compliant soles and
# palms, the robot config's noise. Starts from the quadruple-support stance. The plan's CoM
# height is the stance's (0.88 m). Ideal plant: falls at 6.0 s; what was measured and why:
# docs/control.md, "JVRC-1 on level plates".
name: jvrc1_multi_contact_walk_level
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail_level.yaml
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
      chest: {orientation: start, frame: WAIST_R_S}
  plan: ../../plans/jvrc1_multi_contact_level.yaml
  plan_first_phase: 1
duration: 34.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [-0.036, 0.0]
  posture: {L_SHOULDER_P: -0.5, R_SHOULDER_P: -0.5, L_ELBOW_P: -0.25, R_ELBOW_P: -0.25}
  surface_poses:
    - {surface: left_palm, position: [0.40, 0.23, 0.80], rpy: [0, 0, 0]}
    - {surface: right_palm, position: [0.40, -0.23, 0.80], rpy: [0, 0, 0]}
  com_xy: [0.08, 0.0]
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
