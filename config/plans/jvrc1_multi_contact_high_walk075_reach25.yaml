# Section 5.2's multi-contact locomotion, written by
#   planning/scripts/multi_contact_plan.py --name jvrc1_multi_contact_high_walk075_reach25 --plate-x 0.40 --plate-z 0.90 --hand-y 0.23 --foot-y 0.096 --com-height 0.80 --walk-com-height 0.75 --sole-size 0.2 0.08 --palm-polygon 0.035 0.0245 -0.035 0.0245 -0.01 -0.0245 0.01 -0.0245 --palm-friction 1.2 --hold 2.5
# (slope 45 deg, plate at x = 0.4 m, z = 0.9 m, palms at y = +-0.23 m,
# soles at y = +-0.096 m, 3 cycles of 0.15 m, hands 0.1 / 0.15 / 0.3). See docs/planning.md.
name: jvrc1_multi_contact_high_walk075_reach25
gravity: 9.81
com_height: 0.8
contacts:
  - name: left_sole
    vertices: [[0.1, 0.04], [-0.1, 0.04], [-0.1, -0.04], [0.1, -0.04]]
    friction: 0.7
    swing: {apex_height: 0.05}
  - name: right_sole
    vertices: [[0.1, 0.04], [-0.1, 0.04], [-0.1, -0.04], [0.1, -0.04]]
    friction: 0.7
    swing: {apex_height: 0.05}
  - name: left_palm
    vertices: [[0.035, 0.0245], [-0.035, 0.0245], [-0.01, -0.0245], [0.01, -0.0245]]
    friction: 1.2
    swing: {apex_height: 0.05}
  - name: right_palm
    vertices: [[0.01, 0.0245], [-0.01, 0.0245], [-0.035, -0.0245], [0.035, -0.0245]]
    friction: 1.2
    swing: {apex_height: 0.05}
phases:
  - duration: 2.5   # feet only: the hands reach for the plates
    contacts:
      - {name: left_sole, position: [0, 0.096, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 1   # hands placed: RF-LF-RH-LH
    contacts:
      - {name: left_sole, position: [0, 0.096, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, -0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.1]}
  - duration: 1   # cycle 1: quadruple support, unload LF
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.096, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 1: triple support RF-RH-LH, LF moves to y = 0.246
    com_height: 0.75
    contacts:
      - {name: right_sole, position: [0, -0.096, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 1: quadruple support, unload LH
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 1: triple support RF-LF-RH, LH moves to y = 0.38
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 1: quadruple support, unload RH
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.23, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 1: triple support RF-LF-LH, RH moves to y = -0.08
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 1: quadruple support, unload RF
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 1: triple support LF-RH-LH, RF moves to y = 0.054
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 2: quadruple support, unload LF
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 2: triple support RF-RH-LH, LF moves to y = 0.396
    com_height: 0.75
    contacts:
      - {name: right_sole, position: [0, 0.054, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 2: quadruple support, unload LH
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.38, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 2: triple support RF-LF-RH, LH moves to y = 0.53
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 2: quadruple support, unload RH
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.08, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 2: triple support RF-LF-LH, RH moves to y = 0.07
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 2: quadruple support, unload RF
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 2: triple support LF-RH-LH, RF moves to y = 0.204
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 3: quadruple support, unload LF
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 3: triple support RF-RH-LH, LF moves to y = 0.546
    com_height: 0.75
    contacts:
      - {name: right_sole, position: [0, 0.204, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 3: quadruple support, unload LH
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.53, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 3: triple support RF-LF-RH, LH moves to y = 0.68
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 3: quadruple support, unload RH
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.68, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, 0.07, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 3: triple support RF-LF-LH, RH moves to y = 0.22
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.68, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 3: quadruple support, unload RF
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.68, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.22, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 3: triple support LF-RH-LH, RF moves to y = 0.354
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.68, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.22, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # stop: quadruple support
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, 0.354, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.68, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, 0.22, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.1]}
  - duration: 1.5   # stop: hold
    com_height: 0.75
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, 0.354, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.68, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, 0.22, 0.9], rpy: [0, -0.785398163397, 0], ratio: [0, 0, 0.1]}
