# EXPERIMENTAL — does not succeed (falls at about 5 s, in the first LH move's quadruple support):
# section 5.2's walk on TALOS with the paper's 45° plates, adapted as far as TALOS's 8 N·m wrists
# allow (docs/control.md, "Section 5.2 on the 45° plates"): the hands turned 90° about the plate
# normal (the palm's 0.16 m side along the slope), the plates at 0.95 m, 0.45 m ahead, rubber-padded
# (mu 1.2, config/worlds/guardrail_turned.yaml); Table 3's ratios and timing, 0.10 m moves and the
# CoM 5 cm lower while walking as on the level plates (config/plans/multi_contact_turned.yaml).
# With the turned hands the palms carry their σ_z within 0.02 and the CoM stays within 4 mm of the
# plan through the first LF move (on the paper's pose: 0.03-0.09 instead of 0.12-0.15 and 6 cm),
# but arm_*_6 sits at its 8 N·m limit from t = 0: the force-distribution task's vertical palm force
# needs 1.8-2.8x the wrist's rating, the internal force that would relieve it is not expressible in
# eq. 11's ratios. The test is MultiContactWalkSlow.DISABLED_WalksOnThe45DegreePlates.
name: multi_contact_walk_turned
robot: ../robots/talos.yaml
world: ../worlds/guardrail_turned.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    tasks:
      base: {orientation: start}
      chest: {orientation: start}
    torque_law: {rotor_inertia: 0.5}   # as multi_contact_walk_level.yaml (docs/control.md)
    qp: {time_limit_fraction: 0}       # as multi_contact_walk_level.yaml
  plan: ../plans/multi_contact_turned.yaml
  plan_first_phase: 1
duration: 35.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  surface_poses:   # palms on the plates, turned 90° about the plate normal, by the stance IK
    - {surface: left_palm, position: [0.45, 0.25, 0.95], rpy: [-0.785398163397, 0, 1.57079632679]}
    - {surface: right_palm, position: [0.45, -0.25, 0.95], rpy: [0.785398163397, 0, -1.57079632679]}
  com_xy: [0.09, 0.0]   # the plan's CoM at the start of quadruple support
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria: {metrics: {final_com_error_xy: 0.03, plan_time_left: 0.05}}
