# Section 5.2's multi-contact locomotion, written by
#   planning/scripts/multi_contact_plan.py --name multi_contact_level --slope 0 --plate-x 0.4 --plate-z 0.9 --com-height 0.955 --walk-com-height 0.905 --step 0.10 --left-palm-turn 180
# (slope 0 deg, plate at x = 0.4 m, z = 0.9 m, palms at y = +-0.25 m,
# soles at y = +-0.085 m, 3 cycles of 0.1 m, hands 0.1 / 0.15 / 0.3). See docs/planning.md.
name: multi_contact_level
gravity: 9.81
com_height: 0.955
contacts:
  - name: left_sole
    vertices: [[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]]
    friction: 0.7
    swing: {apex_height: 0.05}
  - name: right_sole
    vertices: [[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]]
    friction: 0.7
    swing: {apex_height: 0.05}
  - name: left_palm
    vertices: [[0.05, 0.08], [-0.05, 0.08], [-0.05, -0.08], [0.05, -0.08]]
    friction: 0.7
    swing: {apex_height: 0.05}
  - name: right_palm
    vertices: [[0.05, 0.08], [-0.05, 0.08], [-0.05, -0.08], [0.05, -0.08]]
    friction: 0.7
    swing: {apex_height: 0.05}
phases:
  - duration: 1.5   # feet only: the hands reach for the plates
    contacts:
      - {name: left_sole, position: [0, 0.085, 0], ratio: [0.5, 0.5, 0.5]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0.5, 0.5, 0.5]}
  - duration: 1   # hands placed: RF-LF-RH-LH
    contacts:
      - {name: left_sole, position: [0, 0.085, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.25, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
  - duration: 1   # cycle 1: quadruple support, unload LF
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.085, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.25, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 1: triple support RF-RH-LH, LF moves to y = 0.185
    com_height: 0.905
    contacts:
      - {name: right_sole, position: [0, -0.085, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.25, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 1: quadruple support, unload LH
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.25, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 1: triple support RF-LF-RH, LH moves to y = 0.35
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 1: quadruple support, unload RH
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.25, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 1: triple support RF-LF-LH, RH moves to y = -0.15
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 1: quadruple support, unload RF
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, -0.085, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 1: triple support LF-RH-LH, RF moves to y = 0.015
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 2: quadruple support, unload LF
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.185, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, 0.015, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 2: triple support RF-RH-LH, LF moves to y = 0.285
    com_height: 0.905
    contacts:
      - {name: right_sole, position: [0, 0.015, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 2: quadruple support, unload LH
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.015, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.35, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 2: triple support RF-LF-RH, LH moves to y = 0.45
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.015, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 2: quadruple support, unload RH
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.015, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.15, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 2: triple support RF-LF-LH, RH moves to y = -0.05
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.015, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 2: quadruple support, unload RF
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, 0.015, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 2: triple support LF-RH-LH, RF moves to y = 0.115
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 3: quadruple support, unload LF
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.285, 0], ratio: [0, 0, 0]}
      - {name: right_sole, position: [0, 0.115, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 3: triple support RF-RH-LH, LF moves to y = 0.385
    com_height: 0.905
    contacts:
      - {name: right_sole, position: [0, 0.115, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # cycle 3: quadruple support, unload LH
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.115, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.45, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1.5   # cycle 3: triple support RF-LF-RH, LH moves to y = 0.55
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.115, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 3: quadruple support, unload RH
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.115, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.55, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.3]}
      - {name: right_palm, position: [0.4, -0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0]}
  - duration: 1.5   # cycle 3: triple support RF-LF-LH, RH moves to y = 0.05
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: right_sole, position: [0, 0.115, 0], ratio: [0.5, 0.5, 0.35]}
      - {name: left_palm, position: [0.4, 0.55, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.3]}
  - duration: 1   # cycle 3: quadruple support, unload RF
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [1, 1, 0.7]}
      - {name: right_sole, position: [0, 0.115, 0], ratio: [0, 0, 0]}
      - {name: left_palm, position: [0.4, 0.55, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1.5   # cycle 3: triple support LF-RH-LH, RF moves to y = 0.215
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [1, 1, 0.7]}
      - {name: left_palm, position: [0.4, 0.55, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.15]}
      - {name: right_palm, position: [0.4, 0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.15]}
  - duration: 1   # stop: quadruple support
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, 0.215, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.55, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, 0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
  - duration: 1.5   # stop: hold
    com_height: 0.905
    contacts:
      - {name: left_sole, position: [0, 0.385, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: right_sole, position: [0, 0.215, 0], ratio: [0.5, 0.5, 0.4]}
      - {name: left_palm, position: [0.4, 0.55, 0.9], rpy: [0, 0, 3.14159265359], ratio: [0, 0, 0.1]}
      - {name: right_palm, position: [0.4, 0.05, 0.9], rpy: [0, 0, 0], ratio: [0, 0, 0.1]}
