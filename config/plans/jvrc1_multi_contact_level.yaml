# Section 5.2's multi-contact locomotion, written by
#   planning/scripts/multi_contact_plan.py --name jvrc1_multi_contact_level --slope 0 --plate-x 0.40 --plate-z 0.80 --hand-y 0.23 --foot-y 0.096 --com-height 0.88 --sole-size 0.2 0.08 --palm-polygon 0.035 0.0245 -0.035 0.0245 -0.01 -0.0245 0.01 -0.0245 --palm-friction 1.0
# (slope 0 deg, plate at x = 0.4 m, z = 0.8 m, palms at y = +-0.23 m,
# soles at y = +-0.096 m, 3 cycles of 0.15 m, hands 0.1 / 0.15 / 0.3). See docs/planning.md.
name: jvrc1_multi_contact_level
gravity: 9.81
com_height: 0.88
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
    friction: 1
    swing: {apex_height: 0.05}
  - name: right_palm
    vertices: [[0.01, 0.0245], [-0.01, 0.0245], [-0.035, -0.0245], [0.035, -0.0245]]
    friction: 1
    swing: {apex_height: 0.05}
phases:
  - duration: 1.5   # feet only: the hands reach for the plates
    contacts:
      - {name: left_sole, position: [0, 0.096, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 1   # hands placed: RF-LF-RH-LH
    contacts:
      - {name: left_sole, position: [0, 0.096, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, -0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
  - duration: 1   # cycle 1: quadruple support, unload LF
    contacts:
      - {name: left_sole, position: [0, 0.096, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 1: triple support RF-RH-LH, LF moves to y = 0.246
    contacts:
      - {name: right_sole, position: [0, -0.096, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 1: quadruple support, unload LH
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 1: triple support RF-LF-RH, LH moves to y = 0.38
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 1: quadruple support, unload RH
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.23, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 1: triple support RF-LF-LH, RH moves to y = -0.08
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 1: quadruple support, unload RF
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, -0.096, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 1: triple support LF-RH-LH, RF moves to y = 0.054
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 2: quadruple support, unload LF
    contacts:
      - {name: left_sole, position: [0, 0.246, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 2: triple support RF-RH-LH, LF moves to y = 0.396
    contacts:
      - {name: right_sole, position: [0, 0.054, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 2: quadruple support, unload LH
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.38, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 2: triple support RF-LF-RH, LH moves to y = 0.53
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 2: quadruple support, unload RH
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.08, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 2: triple support RF-LF-LH, RH moves to y = 0.07
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 2: quadruple support, unload RF
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, 0.054, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 2: triple support LF-RH-LH, RF moves to y = 0.204
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 3: quadruple support, unload LF
    contacts:
      - {name: left_sole, position: [0, 0.396, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 3: triple support RF-RH-LH, LF moves to y = 0.546
    contacts:
      - {name: right_sole, position: [0, 0.204, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 3: quadruple support, unload LH
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.53, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 3: triple support RF-LF-RH, LH moves to y = 0.68
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 3: quadruple support, unload RH
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.68, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, 0.07, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 3: triple support RF-LF-LH, RH moves to y = 0.22
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.68, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 3: quadruple support, unload RF
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, 0.204, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.68, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.22, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 3: triple support LF-RH-LH, RF moves to y = 0.354
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.68, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.22, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # stop: quadruple support
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, 0.354, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.68, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, 0.22, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
  - duration: 1.5   # stop: hold
    contacts:
      - {name: left_sole, position: [0, 0.546, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, 0.354, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.68, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, 0.22, 0.8], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
