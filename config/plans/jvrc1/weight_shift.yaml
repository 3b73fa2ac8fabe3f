# JVRC-1 moves its weight between its feet in double support by the force distribution ratios:
# 0.5/0.5 → 0.9/0.1 → 0.1/0.9 → 0.5/0.5 (left/right, all three axes), holding each: TALOS's plan
# (../weight_shift.yaml) with the soles where JVRC-1's half-sitting posture puts them (see
# bipedal_walk.yaml).
name: jvrc1_weight_shift
gravity: 9.81
com_height: 0.83
contacts:
  - name: left_sole
    vertices: [[0.10, 0.04], [-0.10, 0.04], [-0.10, -0.04], [0.10, -0.04]]
    friction: 0.7
  - name: right_sole
    vertices: [[0.10, 0.04], [-0.10, 0.04], [-0.10, -0.04], [0.10, -0.04]]
    friction: 0.7
phases:
  - duration: 2.0   # hold 0.5 / 0.5
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 1.5   # shift onto the left foot
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.9, 0.9, 0.9]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.1, 0.1, 0.1]}
  - duration: 3.0   # hold 0.9 / 0.1
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.9, 0.9, 0.9]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.1, 0.1, 0.1]}
  - duration: 2.0   # shift onto the right foot
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.1, 0.1, 0.1]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.9, 0.9, 0.9]}
  - duration: 3.0   # hold 0.1 / 0.9
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.1, 0.1, 0.1]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.9, 0.9, 0.9]}
  - duration: 1.5   # back to the middle
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 3.0   # hold 0.5 / 0.5
    contacts:
      - {name: left_sole, position: [0, 0.0948, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.0972, 0], ratio: [0.5, 0.5, 0.5]}
