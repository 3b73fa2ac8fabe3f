# A small campaign (10 short runs) that exercises every feature of `mcid campaign`: seeds, a
# grid crossed with a realism level, drawn pushes, a recovery curve, a goal. The slow tests run
# it (locally, over ssh and as a Slurm array body).
name: smoke
studies:
  - name: stand
    scenario: ../scenarios/stand.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 4
    duration: 2.0
    latency: [0, 2]
    pushes: {link: [base_link, torso_2_link], time: [0.5, 1.0], duration: 0.1, direction_deg: [0, 360], magnitude: [0, 150]}
    recovery_curve: true
    goal: {max_fall_rate: 0.5}
  - name: quadruple_stance
    scenario: ../scenarios/stand_multi_contact.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: [3, 5]
    duration: 2.0
    grid: {controller.params.torque_law.lambda: [20]}
