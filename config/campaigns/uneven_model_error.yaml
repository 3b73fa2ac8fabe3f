# The uneven walk (1 cm tiles, seeds 1-6) under realistic sensing and 1 tick of latency, with the
# robot configuration's model error (±5 % mass, ±5 % CoM, ±10 % inertia, drawn per seed) and
# without it: docs/bullet_sim.md, "The uneven walk under model error".
#   nice mcid campaign config/campaigns/uneven_model_error.yaml --out runs/uneven_model_error --jobs 2
name: uneven_model_error
studies:
  - name: uneven_model_error
    scenario: ../scenarios/uneven_walk.yaml
    sets: [controller.params.qp.time_limit_fraction=0]  # reproducible runs: docs/bullet_sim.md, "Determinism"
    seeds: 6
  - name: uneven_no_model_error
    scenario: ../scenarios/uneven_walk.yaml
    sets: [controller.params.qp.time_limit_fraction=0, plant.model_error.mass=0, plant.model_error.com=0,
           plant.model_error.inertia=0]
    seeds: 6
