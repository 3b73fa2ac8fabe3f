# Section 5.2's stance on TALOS: soles where the default posture has them, palms on plates slanted
# at 45° in front of the robot (the posture comes from the stance IK), with the joint-torque
# limits of that posture. Compare with four_contacts.yaml, the same contacts without the robot.
robot: ../robots/talos.yaml
contacts:
  - {surface: left_sole}
  - {surface: right_sole}
  - {surface: left_palm, position: [0.45, 0.25, 1.25], rpy: [0, -0.785398163397, 0]}
  - {surface: right_palm, position: [0.45, -0.25, 1.25], rpy: [0, -0.785398163397, 0]}
torque_limits: true
