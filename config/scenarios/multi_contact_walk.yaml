# EXPERIMENTAL — does not succeed yet (README, known limits): section 5.2's multi-contact
# locomotion on TALOS, LF → LH → RH → RF along the guardrail, from the quadruple-support stance of
# stand_multi_contact.yaml (the plan's first phase, the hands' reach, is skipped: the start
# posture has the palms on the plates already). Measured: the first foot move lands, then the
# CoM drifts back while the palms carry 0.04-0.09 of the weight instead of Table 3's 0.15, and
# TALOS falls backwards at 4.7 s. The best retune found so far walks 18 of the 19.5 s (1.5
# cycles) and falls in RH's move: --set controller.params.tasks.zmp.weight=50000
# --set controller.params.tasks.hands.pose.weight=1000 --set controller.params.torque_law.lambda=5
# (the CoM stays 6-8 cm behind the plan's 0.135 m lean onto the hands).
# With K = 20 (diag(M) + 0.5), which makes the level-plate walk succeed, it falls at 7.4 s: on
# these plates TALOS's wrists cannot carry Table 3's ratios (docs/control.md, per-phase feasibility).
name: multi_contact_walk
robot: ../robots/talos.yaml
world: ../worlds/guardrail.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    tasks:
      base: {orientation: start}
      chest: {orientation: start}
  plan: ../plans/multi_contact.yaml
  plan_first_phase: 1
duration: 19.5
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  surface_poses:
    - {surface: left_palm, position: [0.45, 0.25, 1.25], rpy: [0, -0.785398163397, 0]}
    - {surface: right_palm, position: [0.45, -0.25, 1.25], rpy: [0, -0.785398163397, 0]}
  com_xy: [0.09, 0.0]   # the plan's CoM at the start of quadruple support
fall: {min_base_height: 0.6, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.05, plan_time_left: 0.05}}
