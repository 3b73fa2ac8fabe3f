# The guardrail of section 5.2 adapted to TALOS (docs/control.md, "Section 5.2 on TALOS"): a
# level plate on the rail at 0.9 m, 0.4 m in front of the robot, instead of the paper's plate
# slanted at 45° at 1.25 m. TALOS's "palms" are the end faces of its grippers: on a level plate
# the palm force runs along the hand, through the wrist centre, so its 8 N·m wrists carry Table
# 3's ratios; on the 45° plate no internal force lets them (mcid cfr --plan ... --robot ...).
type: guardrail
floor_friction: 1.0
guardrail:
  contact_x: 0.40
  contact_y: 0.25
  contact_z: 0.90
  slope_deg: 0
  y_min: -1.0
  y_max: 3.0
  plate_width: 0.20   # near edge at x = 0.30 m: clear of the pelvis box leaning over it
  plate_thickness: 0.02
  rail_thickness: 0.05
  post_spacing: 1.0
  plate_friction: 1.0
