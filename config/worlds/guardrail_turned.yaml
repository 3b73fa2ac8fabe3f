# The multi-contact guardrail of section 5.2 with the paper's plates slanted at 45° (normal into
# the hand (−sin45°, 0, cos45°)), lowered for TALOS's turned hands (config/plans/multi_contact_turned.yaml):
# the plates' surface passes through the palm contacts (0.45, ±0.25, 0.95) m instead of 1.25 m,
# and their friction is 1.2 (rubber-padded plates) instead of 1.0: a vertical palm force on a 45°
# plate has |f_t| = f_n, outside any pyramid with mu ≤ 1 (docs/control.md, "Section 5.2 on the
# 45° plates").
type: guardrail
floor_friction: 1.0
guardrail:
  contact_x: 0.45
  contact_y: 0.25
  contact_z: 0.95
  slope_deg: 45
  y_min: -1.0
  y_max: 3.0
  plate_width: 0.30
  plate_thickness: 0.02
  rail_thickness: 0.05
  post_spacing: 1.0
  plate_friction: 1.2
