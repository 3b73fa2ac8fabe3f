# Inside a narrow scaffold (paper 5.1 b), sized to JVRC-1 as the paper sized it to HRP-5P (0.80 m
# wide at guardrail height inside 0.866 m, 3.3 cm per side). The guardrails sit at JVRC-1's elbows
# (its ELBOW_P links span z 0.85-1.05 m at the walking posture; TALOS's rails are at its elbows,
# 1.05 m, config/worlds/scaffold.yaml). JVRC-1 walking with its arms as its preset holds them
# (SHOULDER_R +-0.17 rad) is 0.7053 m wide at the guardrails' height (`mcid clearance
# config/scenarios/jvrc1/scaffold_walk.yaml`): 0.7053 + 2 x 0.033 = 0.771 m between the guardrails'
# inner faces.
type: scaffold
floor_friction: 1.0
scaffold:
  width: 0.771
  rail_height: 0.95
  rail_thickness: 0.05
  start_x: -1.0
  length: 5.0
  post_spacing: 1.5
