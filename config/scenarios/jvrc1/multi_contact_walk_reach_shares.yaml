# Diagnosis only (session 10; not shipped, no test runs it): multi_contact_walk_reach.yaml (JVRC-1's
# 45° walk from its default posture, the hands' reach) logging the QP's reference torque at four
# joints split per task (diagnostics.task_shares; control/task_shares.hpp), which the plant never
# sees: the same run, about 20 times slower. docs/control.md, "The start from the walking posture
# on JVRC-1", Figure jvrc1_reach_diagnosis.png:
#   build/app/mcid run config/scenarios/jvrc1/multi_contact_walk_reach_shares.yaml \
#       --set controller.plan=../../plans/jvrc1_multi_contact_high_walk075_reach25.yaml \
#       --log-format csv --out R25S
name: jvrc1_multi_contact_walk_reach_shares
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
    diagnostics: {task_shares: [L_SHOULDER_P, L_ELBOW_P, WAIST_P, R_SHOULDER_P]}
  plan: ../../plans/jvrc1_multi_contact_high_walk075.yaml
duration: 2.1   # the 2.5 s reach falls at 2.06 s; the split costs a dense LU per tick (about 12 s a simulated second)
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
