# Round objects and the optional `roll` outcome (sim/labels.h, rule 0): a
# soup can and a cylinder lying on their sides, axes across the push, a ball,
# and, as controls that must never roll, the same cylinder upright and two
# boxes. Camera and noise as scenarios/paper.yaml.
name: round
seed: 1
catalogue: ../assets/objects.yaml
samples:
  - {object: ycb_tomato_soup_can, pose: lying, pushes: {centre: 20, random: 20}}
  - {object: cylinder, pose: lying, pushes: {centre: 20, random: 20}}
  - {object: ball, pose: resting, pushes: {centre: 20, random: 20}}
  - {object: cylinder, pose: upright, pushes: {top: 10, centre: 10, left: 10, right: 10}}
  - {object: biscuit_box, pose: upright, pushes: {top: 10, centre: 10, left: 10, right: 10}}
  - {object: marshmallow_box, pose: upright, pushes: {top: 20}}
start:
  x: [-0.04, 0.04]
  y: [0.74, 0.80]
  yaw_deg: [-8, 8]
push:
  speed: [0.12, 0.18]
  distance_past_contact: [0.10, 0.14]
  approach_distance: 0.03
labels:
  classes: [topple, translate, rotate_left, rotate_right, roll]
camera:
  height: 0.6
  look_at_distance: 0.75
noise: {model: kinect-v1, scale: 1.0}
