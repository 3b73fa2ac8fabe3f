# Section 5.2 on JVRC-1 (issue 11's done-when on the second robot): config/scenarios/jvrc1/
# multi_contact_walk_high.yaml (the 0.90 m plates, keep the two in step) with two changes, both
# from the session-8 diagnosis (docs/control.md, "JVRC-1 on the 45° plates (session 8)"):
# (1) JVRC-1's drives' reflected rotor inertia ON (the robot config's `armature:`, AIST's values;
#     a robot fact the robot config ships off until every JVRC-1 scenario holds with it) and the
#     plant's solver at the 50 iterations the rotor rows need (docs/your_robot.md, "Rotor
#     inertia"): without the rotors Table 1's wrist stiction freezes the hands' swings
#     (JvrcWristsStickInTheHandsSwings) and this walk falls at 12.5 s (ideal plant) / 11.6 s;
# (2) issue 11.3's prioritised solve (qp.contact_consistency hierarchical; the preset: tasks;
#     multi_contact_walk_high.yaml: bounded_slack 0.2): the held contacts' pose and admittance
#     tasks first, the rest with their accelerations kept. With the rows of bounded_slack the
#     palm carrying 0.30 alone turns 1.3-1.9 rad about the plate normal (its F/T CoP on one
#     fingertip, 3.5 cm off the wrist yaw axis, the along-slope friction force's lever swings the
#     hand about that axis) and slides 4-20 cm down the plate; first in the prioritised solve, the
#     palms turn <= 0.1 rad and the walk finishes.
# Everything else as multi_contact_walk_high.yaml (the hands' local CoP at 1e4; the re-plan off).
# Robot config's sensing, seed 1: the plan finishes, final CoM 1.8 cm, palms' sigma_z within
# 0.038 of the plan in every quadruple hold, no rejection, joints <= 0.22 of their speed limits
# (MultiContactWalkSlow.JvrcWithItsRotorsAndThePrioritisedSolveFinishesTheWalk). Not yet issue
# 11.1's success: the palms creep 1.2-1.5 cm down their plates and the left sole lands 1.0 cm from
# where its support began (criterion 1 cm); seed 2's worst palm hold is 0.054 off, seed 4 falls at
# 31.8 s (DISABLED_JvrcWalksOnThe45DegreePlates).
name: jvrc1_multi_contact_walk_high_rotors
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail_padded_high.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    # Issue 10.5's centroidal re-plan off, as in JVRC-1's presets and multi_contact_walk_high.yaml.
    transitions: {centroidal_replan: {enabled: false}}
    tasks:
      base: {orientation: start}
      chest: {orientation: start, frame: WAIST_R_S}   # JVRC-1's chest link
      hands: {local_cop: {weight: 1.0e4}}   # as multi_contact_walk_high.yaml (the edge CoP)
    qp: {contact_consistency: hierarchical}   # change (2) above
  plan: ../../plans/jvrc1_multi_contact_high.yaml
  plan_first_phase: 1
duration: 36.0   # the plan from its second phase: 33.5 s, and the plan clock's holds (1.4 s, seed 1)
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
armature: {enabled: true}          # change (1) above
plant: {solver_iterations: 50}     # what the rotor rows need (docs/your_robot.md)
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
