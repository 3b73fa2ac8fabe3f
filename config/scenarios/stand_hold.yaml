# TALOS holds its default posture on the flat floor with the joint hold controller
# (PD + contact-consistent gravity compensation). `mcid run config/scenarios/stand_hold.yaml`
name: stand_hold
robot: ../robots/talos.yaml
world:
  type: flat
  floor_friction: 1.0
controller:
  type: hold
  kp_per_effort: 10.0     # 1/rad: tau = effort * (kp (q* - q) - kd qdot)
  kd_per_effort: 0.5      # s/rad
  gravity_compensation: true
  target: start           # hold the posture at the start (or: default)
  support_surfaces: [left_sole, right_sole]
duration: 10.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [0.0, 0.0]
  yaw_deg: 0.0
disturbances: []
sensors:                  # the robot's realistic sensing (config/robots/talos.yaml), or: ideal
  ft_weight_compensation: true
fall: {min_base_height: 0.6, link_contact: true}
criteria: {max_base_drift: 0.02, max_tilt_deg: 2.0}
