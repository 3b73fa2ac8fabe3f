# A guardrail with level plates at 0.80 m for JVRC-1's level-plate multi-contact walk
# (config/scenarios/jvrc1/multi_contact_walk_level.yaml), the analogue of TALOS's
# config/worlds/guardrail_level.yaml: the palms' contact line at x 0.40 m, y ±0.23 m.
type: guardrail
floor_friction: 1.0
guardrail:
  contact_x: 0.40
  contact_y: 0.23
  contact_z: 0.80
  slope_deg: 0
  y_min: -1.0
  y_max: 3.0
  plate_width: 0.20
  plate_thickness: 0.02
  rail_thickness: 0.05
  post_spacing: 1.0
  plate_friction: 1.0
