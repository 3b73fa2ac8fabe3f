# TALOS in its default standing posture on both soles, with the joint-torque limits of that
# posture (jet-leg style: the CoM moves, the posture and so the Jacobians stay fixed).
# effort_fraction < 1 keeps a share of every joint's rated torque in reserve.
robot: ../robots/talos.yaml
contacts:
  - {surface: left_sole}
  - {surface: right_sole}
torque_limits: true
effort_fraction: 1.0
