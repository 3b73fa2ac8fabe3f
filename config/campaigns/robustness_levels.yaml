# The flat walk and the stand under drawn pushes at two levels each of sensor noise, actuation
# latency and model error (2 x 2 x 2 conditions, 6 seeds each: 96 runs, 34 minutes with
# --jobs 2 on a loaded 2-core machine). Sized to run in a session; the 400-run campaign at the
# shipped level is robustness.yaml. Within a study every condition meets the same pushes for the
# same seed (paired), so the conditions differ only in the plant's realism.
#   nice mcid campaign config/campaigns/robustness_levels.yaml --out runs/robustness_levels --jobs 2
# Results: docs/campaigns.md, "Fall rates per realism level".
name: robustness_levels
studies:
  - name: flat_walk
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 6
    noise: [1.0, 2.0]           # x the robot configuration's noise and biases
    latency: [1, 2]             # ticks of actuation latency
    model_error: [0.05, 0.10]   # the plant's links: mass, CoM and inertia, each ± this fraction
    pushes: {link: base_link, time: [3.0, 14.0], duration: 0.1, direction_deg: [0, 360], magnitude: [40, 80]}
  - name: stand
    scenario: ../scenarios/stand.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 6
    duration: 6.0
    noise: [1.0, 2.0]
    latency: [1, 2]
    model_error: [0.05, 0.10]
    pushes: {link: base_link, time: [2.0, 4.0], duration: 0.1, direction_deg: [0, 360], magnitude: [100, 250]}
