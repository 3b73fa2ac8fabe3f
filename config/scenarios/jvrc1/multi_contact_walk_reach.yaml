# Diagnosis only (session 10; not shipped, no test runs it): the shipped JVRC-1 45° walk
# (multi_contact_walk.yaml, every controller and plant setting the same) started from the plan's
# first phase, the hands' reach (1.5 s, feet only), from JVRC-1's default posture (arms down)
# instead of the quadruple-support stance: no `plan_first_phase`, no `surface_poses` or `com_xy`,
# and the robot config's default posture. It falls in the reach: a hand strikes the plate's lower
# edge. docs/control.md ("JVRC-1's 45° walk, shipped", the paragraph "The start from the walking
# posture on JVRC-1") has the diagnosis and its commands:
# - the 2.5 s reach: --set controller.plan=../../plans/jvrc1_multi_contact_high_walk075_reach25.yaml
# - the QP's torque split per task: multi_contact_walk_reach_shares.yaml (the same run);
# - the forearms turned to the plates' arm branch (the finding, not shipped): the eight
#   `--set initial_state.posture.*` options the docs give. The posture below lists the default
#   posture's zeros of those joints only so that --set reaches them.
name: jvrc1_multi_contact_walk_reach
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail_padded_high.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    transitions: {centroidal_replan: {enabled: true, dcm_follows_clock: true}}
    dcm: {max_zmp_modification: 0.20}
    tasks:
      base: {orientation: start}
      chest: {orientation: start, frame: WAIST_R_S}
      hands:
        local_cop: {weight: 1.0e4}
        admittance: {force: {kp: 0.5}, tangential_force_scale: 0.1}
    qp: {contact_consistency: hierarchical}
    estimator: {yaw: gyro}
  plan: ../../plans/jvrc1_multi_contact_high_walk075.yaml
duration: 5.0   # the reach and the hands' placement; the falls are within it (the walk: 36 s)
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
armature: {enabled: true}
plant: {solver_iterations: 50}
initial_state:
  base_xy: [-0.036, 0.0]
  posture: {L_SHOULDER_Y: 0.0, L_ELBOW_Y: 0.0, L_WRIST_R: 0.0, L_WRIST_Y: 0.0,
            R_SHOULDER_Y: 0.0, R_ELBOW_Y: 0.0, R_WRIST_R: 0.0, R_WRIST_Y: 0.0}
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
