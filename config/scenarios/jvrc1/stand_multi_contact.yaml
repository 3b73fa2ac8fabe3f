# Section 5.2's quadruple-support stance on JVRC-1: both soles, and both palms (the fingertips of
# the fixed grippers) on the plates slanted at 45° of config/worlds/jvrc1/guardrail.yaml, the hands
# carrying 10 % of the weight each (Table 3's ratios at hand placement), with the paper's
# whole-body controller (multi-contact preset: Table 2, K = 20 diag(M)), joint friction (eq. 50)
# and compliant soles and palms. Pushes at the waist:
#   mcid run config/scenarios/jvrc1/stand_multi_contact.yaml --push base_link,4,0.1,0,150,0
name: jvrc1_stand_multi_contact
robot: ../../robots/jvrc1.yaml
world: ../../worlds/jvrc1/guardrail.yaml
controller:
  type: wbc
  preset: ../../controllers/jvrc1/multi_contact.yaml   # Table 2, JVRC-1's chest link
  params:
    tasks:
      base: {orientation: start}
      chest: {orientation: start}
  plan: hold
  support_surfaces: [left_sole, right_sole, left_palm, right_palm]
  ratios: [[0.5, 0.5, 0.4], [0.5, 0.5, 0.4], [0.0, 0.0, 0.1], [0.0, 0.0, 0.1]]
duration: 10.0
rates: {plant_hz: 1000, control_hz: 1000}
seed: 1
initial_state:
  base_xy: [-0.036, 0.0]   # the soles' centres at x = 0
  # The stance IK starts from (and pulls towards) the default posture with these arm angles, the
  # arms reaching forward and down in the sagittal plane (JVRC-1 has no wrist pitch: the forearm
  # must lie along the plate normal).
  posture: {L_SHOULDER_P: -0.5, R_SHOULDER_P: -0.5, L_ELBOW_P: -0.25, R_ELBOW_P: -0.25}
  surface_poses:
    - {surface: left_palm, position: [0.40, 0.23, 0.80], rpy: [0, -0.785398163397, 0]}
    - {surface: right_palm, position: [0.40, -0.23, 0.80], rpy: [0, -0.785398163397, 0]}
  com_xy: [0.08, 0.0]   # the plan's CoM in this stance (the ratios' ZMP)
sensors:
  ft_weight_compensation: true
fall: {min_base_height: 0.5, link_contact: true}
criteria:
  max_base_drift: 0.02
  max_tilt_deg: 10.0
  metrics: {final_com_error_xy: 0.02}
