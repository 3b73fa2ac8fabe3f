# Rough uneven terrain and the narrow entrance of a scaffold (paper 5.1 c), sized to JVRC-1 as the
# paper sized it to HRP-5P (shoulders 0.57 m wide through a 0.62 m entrance, 2.5 cm per side).
# JVRC-1 with its arms hanging (SHOULDER_R 0, jvrc1/entrance_walk.yaml) is widest at its shoulders
# (SHOULDER_P links): 0.5950 m over the posts' height (`mcid clearance
# config/scenarios/jvrc1/entrance_walk.yaml`), close to HRP-5P's 0.57 m: 0.5950 + 2 x 0.025 =
# 0.645 m between the posts. Tiles as in ../uneven.yaml, the entrance posts at x = 1.8 m.
type: uneven
floor_friction: 1.0
uneven:
  amplitude: 0.01
  tile_size: 0.25
  start_x: 0.3
  length: 3.0
  half_width: 0.75
  entrance: true
  entrance_x: 1.8
  entrance_width: 0.645
  entrance_height: 2.0
  post_thickness: 0.08
