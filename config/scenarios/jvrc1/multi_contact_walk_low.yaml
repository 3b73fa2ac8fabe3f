# Section 5.2's multi-contact walk on JVRC-1 with the plates at 0.80 m: the first attempt, kept for
# the diagnosis (the shipped walk is multi_contact_walk.yaml: the plates at 0.90 m, the rotors and
# the prioritised solve). Sideways along the guardrail with both palms on
# the plates slanted at 45° (config/worlds/jvrc1/guardrail.yaml), LF → LH → RH → RF three times,
# 2.5 s cycles of 1.0 s quadruple then 1.5 s triple support, Table 3's ratios
# (config/plans/jvrc1_multi_contact.yaml, written by planning/scripts/multi_contact_plan.py), with
# the paper's whole-body controller (multi-contact preset: Table 2, K = 20 diag(M)), joint friction
# (eq. 50), compliant soles and palms and the robot config's sensor noise. It starts from the
# quadruple-support stance of stand_multi_contact.yaml (the plan's first phase, the hands' reach,
# is skipped). Why JVRC-1 and not TALOS: docs/control.md, "Section 5.2: per-phase feasibility".
# EXPERIMENTAL — does not succeed yet: falls at 7.05 s with the robot config's sensing (11.6 s on
# the ideal plant, 7.2 s there on the unpadded plates; the lean onto the hands is not realised,
# docs/control.md, "JVRC-1 on the 45° plates: the closed chain's CoM mobility"; the plates 0.10 m
# higher: multi_contact_walk_high.yaml). The plates are rubber-padded (mu 1.2, config/worlds/jvrc1/guardrail_padded.yaml; the plan's palm pyramids
# likewise): a vertical palm force on a 45° plate is on the edge of a mu = 1 cone. What is open:
# docs/control.md, "Section 5.2 on the 45° plates" (not run by a test; the shipped 45° walk,
# multi_contact_walk.yaml, is MultiContactWalkSlow.JvrcWalksOnThe45DegreePlates).
name: jvrc1_multi_contact_walk_low
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail_padded.yaml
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
  plan: ../../plans/jvrc1_multi_contact.yaml
  plan_first_phase: 1
duration: 34.0   # the plan from its second phase: 33.5 s
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [-0.036, 0.0]   # the soles' centres at x = 0
  posture: {L_SHOULDER_P: -0.5, R_SHOULDER_P: -0.5, L_ELBOW_P: -0.25, R_ELBOW_P: -0.25}
  surface_poses:
    - {surface: left_palm, position: [0.40, 0.23, 0.80], rpy: [0, -0.785398163397, 0]}
    - {surface: right_palm, position: [0.40, -0.23, 0.80], rpy: [0, -0.785398163397, 0]}
  com_xy: [0.08, 0.0]
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
