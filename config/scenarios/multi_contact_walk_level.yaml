# Section 5.2's multi-contact locomotion on TALOS, adapted to its wrists (docs/control.md,
# "Section 5.2: per-phase feasibility"): sideways along a guardrail whose plates are level at
# 0.9 m instead of slanted at 45° (config/worlds/guardrail_level.yaml), LF → LH → RH → RF three
# times, 2.5 s cycles (1.0 s quadruple, 1.5 s triple support), Table 3's ratios
# (config/plans/multi_contact_level.yaml), 0.10 m per move and the CoM 5 cm lower while walking
# (the soles' reach). The multi-contact preset (Table 2, K = 20 (diag(M) + 0.5), the anti-windup of
# section 5), Table 1's joint friction, compliant soles and palms, the robot config's noise. It
# starts from the quadruple-support stance (the plan's first phase, the hands' reach, skipped;
# multi_contact_walk_level_reach.yaml starts from the walking posture). The left palm's target is
# turned 180 deg about the plate normal (the same rectangle): TALOS's palm frames are not mirror
# images, and with equal targets the left arm's posture has arm_left_7 on its +0.68 rad stop
# (18 % of the walk's ticks within 0.01 rad of it; docs/control.md, "The hands' reach from the
# walking posture").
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
    # K = 20 (diag(M) + J_r) with J_r = 0.5 kg·m² on the joint rows, the TALOS retune of the
    # bipedal preset (docs/control.md, "Rotor inertia in K"): TALOS's URDF has no reflected rotor
    # inertia, so K = 20 diag(M) on a swinging ankle cannot break Table 1's 5 N·m stiction, the
    # ankle stays put and the sole lands rolled 9.5° and 1.5 cm off its plan (docs/control.md,
    # "Section 5.2 in closed loop"). Table 2's contact weights (1e4) otherwise.
    torque_law: {rotor_inertia: 0.5}
    # No wall-clock budget on the QP in this simulated run: on a loaded machine the 0.5 ms budget
    # runs out and the safe command is sent, which a slower computer would not do in sim time.
    qp: {time_limit_fraction: 0}
  plan: ../plans/multi_contact_level.yaml
  plan_first_phase: 1
duration: 35.0   # the plan from its second phase: 33.5 s, and touchdown delays (the plan clock waits)
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  surface_poses:   # palms on the level plates, by the stance IK
    - {surface: left_palm, position: [0.4, 0.25, 0.9], rpy: [0, 0, 3.14159265359]}
    - {surface: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0]}
  com_xy: [0.09, 0.0]   # the plan's CoM at the start of quadruple support
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
