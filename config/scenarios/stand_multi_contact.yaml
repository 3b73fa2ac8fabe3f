# Section 5.2's quadruple-support stance: TALOS on both soles with both palms on the guardrail's
# plates slanted at 45°, the hands carrying 10 % of the weight each (Table 3's ratios at hand
# placement), with the paper's whole-body controller (multi-contact preset, λ = 20), joint
# friction (eq. 50) and compliant soles and palms. Pushes at the waist:
#   mcid run config/scenarios/stand_multi_contact.yaml --push base_link,4,0.1,0,150,0
name: stand_multi_contact
robot: ../robots/talos.yaml
world: ../worlds/guardrail.yaml
controller:
  type: wbc
  preset: multi_contact
  params:
    tasks:
      base: {orientation: start}    # leaning forward to the plates, as the IK placed it
      chest: {orientation: start}
  plan: hold
  support_surfaces: [left_sole, right_sole, left_palm, right_palm]
  ratios: [[0.5, 0.5, 0.4], [0.5, 0.5, 0.4], [0.0, 0.0, 0.1], [0.0, 0.0, 0.1]]
duration: 10.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  surface_poses:   # palms on the plates (config/worlds/guardrail.yaml), by the stance IK
    - {surface: left_palm, position: [0.45, 0.25, 1.25], rpy: [0, -0.785398163397, 0]}
    - {surface: right_palm, position: [0.45, -0.25, 1.25], rpy: [0, -0.785398163397, 0]}
  com_xy: [0.09, 0.0]
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria:                 # it starts leaning 18° towards the plates
  max_base_drift: 0.02
  max_tilt_deg: 20.0
  metrics: {final_com_error_xy: 0.02}
