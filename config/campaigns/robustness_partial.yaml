# The first 48 seeds of robustness.yaml's flat walk and its first 113 of the quadruple stance:
# what ran by the end of session 5 (the same study names, seeds and drawn pushes, hence the same
# run directories; docs/campaigns.md, "The robustness campaign on today's walk"). Run into the
# same --out as robustness.yaml, the full campaign resumes from it.
#   nice -n 19 mcid campaign config/campaigns/robustness.yaml --out runs/robustness --jobs 2
# No goal here: issue 13.5 asks for at most 1 % falls over at least 200 runs of each study.
name: robustness
studies:
  - name: flat_walk
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 48
    noise: [1.0]
    latency: [1]
    pushes: {link: base_link, time: [3.0, 14.0], duration: 0.1, direction_deg: [0, 360], magnitude: 80}
  - name: quadruple_stance
    scenario: ../scenarios/stand_multi_contact.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 113
    duration: 8.0
    noise: [1.0]
    latency: [1]
    pushes: {link: base_link, time: [2.0, 6.0], duration: 0.1, direction_deg: [0, 360], magnitude: 100}
