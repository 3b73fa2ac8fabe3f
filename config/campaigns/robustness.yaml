# Monte-Carlo robustness of the two shipped motions under realistic sensing (the robot
# configuration's noise, 1 tick of actuation latency, its model error drawn per seed) and a push
# at the level the project holds the paper's scenarios to (issue 11: 0.1 s waist pushes of
# 80-100 N), in any horizontal direction, at any time of the motion. Goal: fall rate ≤ 1 %.
#   nice mcid campaign config/campaigns/robustness.yaml --jobs 2
name: robustness
studies:
  - name: flat_walk
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 400
    noise: [1.0]
    latency: [1]
    pushes: {link: base_link, time: [3.0, 14.0], duration: 0.1, direction_deg: [0, 360], magnitude: 80}
    goal: {max_fall_rate: 0.01}
  - name: quadruple_stance
    scenario: ../scenarios/stand_multi_contact.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 400
    duration: 8.0
    noise: [1.0]
    latency: [1]
    pushes: {link: base_link, time: [2.0, 6.0], duration: 0.1, direction_deg: [0, 360], magnitude: 100}
    goal: {max_fall_rate: 0.01}
