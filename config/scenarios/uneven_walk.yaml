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
    # robot by 1-4 deg, which the plan's yaw does not see (6 of seeds 1-10 finished with the
    # plan's yaw). Eq. 13's anchors and the centroidal re-plan are the preset's (touchdown, on;
    # issue 10.5; docs/control.md, "The centroidal reference under the plan clock").
    estimator: {yaw: gyro}
    # A late landing keeps descending while the plan clock holds (section 5.1's enlarged phase):
    # a swing foot that trails its plan over a low tile is still 1-2 cm up when the 0.2 s hold
    # times out, the plan then loads it and the robot falls over it (seed 2, a knee on a tile
    # at 8.2 s). With the descent the 10 seeds 1-10 finish the plan without a fall (ideal plant;
    # final CoM 1.2-4.3 cm, seed 7 5.5 cm; docs/control.md, "The uneven floor").
    transitions: {descent_speed: 0.1}
    # The flat walk's swing-foot tracking (issue 12.7, flat_walk.yaml; docs/control.md, "Swing-foot
    # tracking on the flat walk"): eq. 27's base bound sized to TALOS and Table 2's multi-contact
    # feet. With them seeds 1-10 succeed with realistic sensing, final CoM 2.0-3.1 cm (seed 7
    # 2.5 cm, 5.5 cm before), with the preset's re-plan and touchdown anchors (issue 10.5)
    # 0.4-1.6 cm, the contact detection's +-0.2 s still absorbing the tiles' early and late
    # landings (plan clock holding 5-147 ticks, catching up 400-1000 per walk).
    anti_windup: {max_base_angular_acceleration_deg: [25, 25, 25]}
    tasks: {feet: {pose: {kp: 1000, kd: 100, weight: 10000}}}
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
