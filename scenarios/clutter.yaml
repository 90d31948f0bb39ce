# The paper scenario (scenarios/paper.yaml, the same samples drawn the same way)
# with clutter: one to three other objects beside or behind the pushed one,
# 2.5-8 cm away (sim/clutter.h). Distractors draw from their own random
# stream, so every pushed object, pose, start and push equals paper's.
name: clutter
seed: 1
catalogue: ../assets/objects.yaml
samples:
  - {object: cookie_pack, pose: flat, pushes: {centre: 6, right: 6, left: 6}}
  - {object: marshmallow_box, pose: upright, pushes: {top: 12, bottom: 9, right: 6, left: 6}}
  - {object: biscuit_box, pose: upright, pushes: {top: 12, bottom: 9, right: 6, left: 6}}
  - {object: book, pose: flat, pushes: {centre: 6, right: 6, left: 6}}
  - {object: yoghurt_bottle, pose: upright, pushes: {top: 6, bottom: 6, right: 3, left: 3}}
  # The mug. Pushed high with its handle to one side (yaw 180°), it tips over
  # its foot onto its side; with the handle away from the camera it would tilt
  # onto the handle and fall back. For the other pushes the handle is turned
  # away (yaw 90°), so that its silhouette is centred on its body; pushed
  # mid-height it slides, where a low push on its narrow foot often turns it.
  - {object: coffee_cup, pose: upright, pushes: {top: 3}, start: {yaw_deg: [172, 188]}}
  - {object: coffee_cup, pose: upright, pushes: {centre: 6, right: 5}, start: {yaw_deg: [82, 98]}}
start:
  x: [-0.04, 0.04]
  y: [0.74, 0.80]
  yaw_deg: [-8, 8]
push:
  speed: [0.12, 0.18]
  distance_past_contact: [0.10, 0.14]
  approach_distance: 0.03
  direction_jitter_deg: 2
  lateral_jitter: 0.004
  vertical_jitter: 0.004
camera:
  height: 0.6
  look_at_distance: 0.75
noise: {model: kinect-v1, scale: 1.0}
distractors:
  count: [1, 3]
  objects: [ycb_cracker_box, ycb_gelatin_box, ycb_mustard_bottle, ycb_tomato_soup_can, marshmallow_box, coffee_cup]
  gap: [0.025, 0.08]
