# Section 5.2's multi-contact locomotion on TALOS, adapted to its wrists (docs/control.md,
# "Section 5.2: per-phase feasibility"): sideways along a guardrail whose plates are level at
# 0.9 m instead of slanted at 45° (config/worlds/guardrail_level.yaml), LF → LH → RH → RF three
# times, 2.5 s cycles (1.0 s quadruple, 1.5 s triple support), Table 3's ratios
# (config/plans/multi_contact_level.yaml), 0.10 m per move and the CoM 5 cm lower while walking
# (the soles' reach). The multi-contact preset (Table 2, K = 20 diag(M), the anti-windup of
# section 5), Table 1's joint friction, compliant soles and palms, the robot config's noise. It
# starts from the quadruple-support stance (the plan's first phase, the hands' reach, skipped).
name: multi_contact_walk_level
robot: ../robots/talos.yaml
world: ../worlds/guardrail_level.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    tasks:
      base: {orientation: start}    # leaning towards the plates, as the stance IK placed it
      chest: {orientation: start}
      # Issue 11.3, "contact tasks scaled to the CoM task": Table 2's 1e4 on the soles' and palms'
      # pose tasks lets the QP buy CoM acceleration with contact accelerations the closed chain
      # cannot realise (docs/control.md, "Section 5.2 in closed loop").
      feet: {pose: {weight: 1.0e10}}
      hands: {pose: {weight: 1.0e10}}
  plan: ../plans/multi_contact_level.yaml
  plan_first_phase: 1
duration: 33.6   # the plan from its second phase: 33.5 s
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  surface_poses:   # palms on the level plates, by the stance IK
    - {surface: left_palm, position: [0.4, 0.25, 0.9], rpy: [0, 0, 0]}
    - {surface: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0]}
  com_xy: [0.09, 0.0]   # the plan's CoM at the start of quadruple support
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
