# The paper's 11-step walk (section 5.1 a) for JVRC-1: 0.25 m steps, 0.7 s single support and
# 0.35 s double support, ratios (0.5, 0.5, 0.5) at the start and the end and 1 / 0 in single
# support, interpolated in the transfer phases: TALOS's plan (../bipedal_walk.yaml) with JVRC-1's
# feet. World frame: the mid-soles point of JVRC-1's half-sitting posture (scenario base_xy
# -0.036 m), x forward; the RSDF soles are 0.192 m apart and both 1.2 mm right of the ankles
# (y = 0.0948 and -0.0972). The right foot steps first; the robot stops with the right foot
# 0.25 m ahead of the left (x = 2.75 m). 1.5 s hold + 0.5 s transfer to start, 0.5 s transfer +
# 1.5 s hold to stop.
# Each phase gives the ratio of every active contact at the phase END (see docs/planning.md).
name: jvrc1_bipedal_walk
gravity: 9.81
com_height: 0.83        # m above the floor; the half-sitting posture has its CoM at 0.858 m
contacts:
  - name: left_sole
    vertices: [[0.10, 0.04], [-0.10, 0.04], [-0.10, -0.04], [0.10, -0.04]]
    friction: 0.7
    swing: {apex_height: 0.06, toe_lift_angle: 0.1, heel_strike_angle: 0.1}
  - name: right_sole
    vertices: [[0.10, 0.04], [-0.10, 0.04], [-0.10, -0.04], [0.10, -0.04]]
    friction: 0.7
    swing: {apex_height: 0.06, toe_lift_angle: 0.1, heel_strike_angle: 0.1}
phases:
  - duration: 1.5   # start: hold
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 0.5   # transfer onto the left foot
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [1, 1, 1]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0, 0, 0]}
  - duration: 0.7   # step 1: right foot swings to x = 0.25
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the right foot
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0.25, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.7   # step 2: left foot swings to x = 0.5
    contacts:
      - {name: right_sole, position: [0.25, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the left foot
    contacts:
      - {name: left_sole, position: [0.5, 0.0948, 0], ratio: [1, 1, 1]}
      - {name: right_sole, position: [0.25, -0.0972, 0], ratio: [0, 0, 0]}
  - duration: 0.7   # step 3: right foot swings to x = 0.75
    contacts:
      - {name: left_sole, position: [0.5, 0.0948, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the right foot
    contacts:
      - {name: left_sole, position: [0.5, 0.0948, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0.75, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.7   # step 4: left foot swings to x = 1
    contacts:
      - {name: right_sole, position: [0.75, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the left foot
    contacts:
      - {name: left_sole, position: [1, 0.0948, 0], ratio: [1, 1, 1]}
      - {name: right_sole, position: [0.75, -0.0972, 0], ratio: [0, 0, 0]}
  - duration: 0.7   # step 5: right foot swings to x = 1.25
    contacts:
      - {name: left_sole, position: [1, 0.0948, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the right foot
    contacts:
      - {name: left_sole, position: [1, 0.0948, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [1.25, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.7   # step 6: left foot swings to x = 1.5
    contacts:
      - {name: right_sole, position: [1.25, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the left foot
    contacts:
      - {name: left_sole, position: [1.5, 0.0948, 0], ratio: [1, 1, 1]}
      - {name: right_sole, position: [1.25, -0.0972, 0], ratio: [0, 0, 0]}
  - duration: 0.7   # step 7: right foot swings to x = 1.75
    contacts:
      - {name: left_sole, position: [1.5, 0.0948, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the right foot
    contacts:
      - {name: left_sole, position: [1.5, 0.0948, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [1.75, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.7   # step 8: left foot swings to x = 2
    contacts:
      - {name: right_sole, position: [1.75, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the left foot
    contacts:
      - {name: left_sole, position: [2, 0.0948, 0], ratio: [1, 1, 1]}
      - {name: right_sole, position: [1.75, -0.0972, 0], ratio: [0, 0, 0]}
  - duration: 0.7   # step 9: right foot swings to x = 2.25
    contacts:
      - {name: left_sole, position: [2, 0.0948, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the right foot
    contacts:
      - {name: left_sole, position: [2, 0.0948, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [2.25, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.7   # step 10: left foot swings to x = 2.5
    contacts:
      - {name: right_sole, position: [2.25, -0.0972, 0], ratio: [1, 1, 1]}
  - duration: 0.35   # transfer onto the left foot
    contacts:
      - {name: left_sole, position: [2.5, 0.0948, 0], ratio: [1, 1, 1]}
      - {name: right_sole, position: [2.25, -0.0972, 0], ratio: [0, 0, 0]}
  - duration: 0.7   # step 11: right foot swings to x = 2.75
    contacts:
      - {name: left_sole, position: [2.5, 0.0948, 0], ratio: [1, 1, 1]}
  - duration: 0.5   # stop: transfer to both feet
    contacts:
      - {name: left_sole, position: [2.5, 0.0948, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [2.75, -0.0972, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 1.5   # stop: hold
    contacts:
      - {name: left_sole, position: [2.5, 0.0948, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [2.75, -0.0972, 0], ratio: [0.5, 0.5, 0.5]}
