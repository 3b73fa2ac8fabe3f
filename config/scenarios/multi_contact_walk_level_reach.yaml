# Section 5.2's multi-contact locomotion on TALOS as multi_contact_walk_level.yaml, but started
# where the paper starts: from the walking posture (the robot config's default posture), the hands
# reach for the level plates in the plan's first phase (feet only), then LF -> LH -> RH -> RF three
# times. Two changes to the plan (config/plans/multi_contact_level_reach.yaml): the left palm's
# target is turned 180 deg about the plate normal (the same 0.10 x 0.16 m rectangle), and the reach
# takes 2.5 s instead of 1.5 s (in 1.5 s the shoulders arm_*_1 reach 0.90 of their speed limits,
# in 2.5 s the worst joint 0.65).
# TALOS's right palm frame is the left's mirror image turned 180 deg about its normal, so equal
# targets ask the two arms for non-mirror postures, and the left one's puts arm_left_7 on its
# 0.68 rad limit: from the walking posture the left palm cannot follow its path, the palm task takes
# the legs and torso instead (the knees straighten, the torso pitches 0.7 rad), that wrist reaches
# its rating and its limit, and the robot falls (docs/control.md, "The hands' reach from the
# walking posture (issue 11.1)").
name: multi_contact_walk_level_reach
robot: ../robots/talos.yaml
world: ../worlds/guardrail_level.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    tasks:
      base: {orientation: start}    # upright, as the walking posture stands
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
  plan: ../plans/multi_contact_level_reach.yaml
duration: 39.0   # the plan: 36 s, and touchdown delays (the plan clock waits)
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
