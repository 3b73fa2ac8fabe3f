# The paper's 11-step walk (section 5.1 c) over the rough uneven floor without the scaffold
# entrance: seeded 1 cm tiles (config/worlds/uneven.yaml), the flat walk's plan (which assumes a
# flat floor: the feet land up to 1 cm early, the contact-detection adjustment of +-0.2 s absorbs
# it), the bipedal preset, friction (eq. 50) and compliant soles. `--seed N` draws another
# terrain. Success: no fall, the plan finishes, the final CoM within 5 cm of the plan.
name: uneven_walk
robot: ../robots/talos.yaml
world: ../worlds/uneven.yaml
controller:
  type: wbc
  preset: bipedal
  plan: ../plans/bipedal_walk.yaml
  params:
    # The base yaw integrated from the gyro instead of the plan's (a deviation from the paper,
    # which merges the desired yaw; docs/control.md, "The uneven floor"): the tiles turn the
    # robot by 1-4 deg, which the plan's yaw does not see. 9 of seeds 1-10 finish (6 of 10 with
    # the plan's yaw). Eq. 13 keeps the paper's planned anchors (with `anchor: touchdown` too,
    # seed 2 finishes and seed 1 falls).
    estimator: {yaw: gyro}
duration: 18.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [0.0, 0.0]
  yaw_deg: 0.0
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria:
  max_tilt_deg: 15.0
  metrics: {final_com_error_xy: 0.05, plan_time_left: 0.0}
