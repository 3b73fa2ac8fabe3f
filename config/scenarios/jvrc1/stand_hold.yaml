# JVRC-1 holds its half-sitting posture on the flat floor with the joint hold controller
# (PD + contact-consistent gravity compensation): a smoke test of the robot in the plant (its
# convex-hull colliders, friction, compliant soles). `mcid run config/scenarios/jvrc1/stand_hold.yaml`
name: jvrc1_stand_hold
robot: ../../robots/jvrc1.yaml
world:
  type: flat
  floor_friction: 1.0
controller:
  type: hold
  kp_per_effort: 10.0     # 1/rad: tau = effort * (kp (q* - q) - kd qdot)
  kd_per_effort: 0.5      # s/rad
  gravity_compensation: true
  target: start
  support_surfaces: [left_sole, right_sole]
duration: 10.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria: {max_base_drift: 0.02, max_tilt_deg: 2.0}
