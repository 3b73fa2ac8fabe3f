# Push-recovery curves: the largest 0.1 s waist push survived against its direction, standing,
# walking and in quadruple support, with realistic sensing (push_recovery_<study>.png).
#   nice mcid campaign config/campaigns/push_recovery.yaml --jobs 2
name: push_recovery
studies:
  - name: stand
    scenario: ../scenarios/stand.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 96
    duration: 6.0
    pushes: {link: base_link, time: 3.0, duration: 0.1, direction_deg: [0, 360], magnitude: [0, 600]}
    recovery_curve: true
  - name: flat_walk
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 96
    pushes: {link: base_link, time: [4.0, 12.0], duration: 0.1, direction_deg: [0, 360], magnitude: [0, 250]}
    recovery_curve: true
  - name: quadruple_stance
    scenario: ../scenarios/stand_multi_contact.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 96
    duration: 7.0
    pushes: {link: base_link, time: 3.0, duration: 0.1, direction_deg: [0, 360], magnitude: [0, 700]}
    recovery_curve: true
