# JVRC-1 stands in double support with the paper's whole-body controller (bipedal preset: Table 2,
# K = λ diag(M)), joint friction on (eq. 50) and compliant soles, and rejects pushes at the waist:
#   mcid run config/scenarios/jvrc1/stand.yaml --push base_link,5,0.1,0,150,0
# What differs from TALOS's stand and why: docs/your_robot.md.
name: jvrc1_stand
robot: ../../robots/jvrc1.yaml
world:
  type: flat
  floor_friction: 1.0
controller:
  type: wbc
  preset: ../../controllers/jvrc1/bipedal.yaml   # Table 2 with 3 changes for JVRC-1
  plan: hold
  support_surfaces: [left_sole, right_sole]
duration: 20.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [0.0, 0.0]
  yaw_deg: 0.0
disturbances: []
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria: {max_base_drift: 0.10, max_tilt_deg: 10.0}
