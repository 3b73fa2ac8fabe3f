# JVRC-1's scaffold walk (scaffold_walk.yaml) with its bipedal preset alone, without the scenario's
# two changes (the softer posture task, the angular momentum at 500): the run that falls at 4.6 s,
# kept for the diagnosis in docs/your_robot.md ("The collision walks on JVRC-1"). It logs the QP's
# reference torque at the left shoulder roll and the waist roll split into one share per task
# (diagnostics.task_shares; control/task_shares.hpp), which costs a dense LU per tick:
#   build/app/mcid run config/scenarios/jvrc1/scaffold_walk_table2.yaml --duration 2.8 --out OUT
#   /usr/bin/python3 app/plots/task_shares.py docs/figures/jvrc1_scaffold_task_shares.png \
#       --from 1.4 --to 2.8 OUT=preset
name: jvrc1_scaffold_walk_table2
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/scaffold.yaml
controller:
  type: wbc
  preset: ../../controllers/jvrc1/bipedal.yaml
  plan: ../../plans/jvrc1/bipedal_walk.yaml
  params:
    estimator: {anchor: touchdown}
    diagnostics: {task_shares: [L_SHOULDER_R, WAIST_R]}
duration: 18.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [-0.036, 0.0]
  yaw_deg: 0.0
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria:
  max_tilt_deg: 15.0
  metrics: {final_com_error_xy: 0.05, plan_time_left: 0.0}
  min_metrics: {unexpected_contacts: 1}
