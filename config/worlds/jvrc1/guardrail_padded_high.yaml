# config/worlds/jvrc1/guardrail_padded.yaml with the plates' contact line 0.10 m higher (z 0.90 m
# instead of 0.80 m), for config/scenarios/jvrc1/multi_contact_walk_high.yaml: at 0.80 m JVRC-1's
# arms reach the plates almost straight and the four-contact chain nearly locks the CoM's forward
# motion (docs/control.md, "JVRC-1 on the 45° plates: the closed chain's CoM mobility").
type: guardrail
floor_friction: 1.0
guardrail:
  contact_x: 0.40
  contact_y: 0.23
  contact_z: 0.90
  y_min: -1.0
  y_max: 3.0
  plate_width: 0.30
  plate_thickness: 0.02
  rail_thickness: 0.05
  post_spacing: 1.0
  plate_friction: 1.2
