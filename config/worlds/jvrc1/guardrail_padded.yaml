# config/worlds/jvrc1/guardrail.yaml (section 5.2's 45° plates sized for JVRC-1) with rubber-padded
# plates, friction 1.2 instead of 1.0, for the walk (config/scenarios/jvrc1/multi_contact_walk_low.yaml):
# a vertical palm force on a 45° plate has |f_t| = f_n, on the edge of a mu = 1 cone and outside
# the plan's mu = 0.7 pyramid, so the QP had to tilt the palm forces to the pyramid's edge
# (docs/control.md, "Section 5.2 on the 45° plates"). The stance (stand_multi_contact.yaml) keeps
# the unpadded plates.
type: guardrail
floor_friction: 1.0
guardrail:
  contact_x: 0.40
  contact_y: 0.23
  contact_z: 0.80
  y_min: -1.0
  y_max: 3.0
  plate_width: 0.30
  plate_thickness: 0.02
  rail_thickness: 0.05
  post_spacing: 1.0
  plate_friction: 1.2
