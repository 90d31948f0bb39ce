# A handful of samples for tests: every push category, a tall box that
# topples, a flat book that turns and slides, and a scanned YCB bottle. Runs
# in seconds.
name: smoke
seed: 7
catalogue: ../assets/objects.yaml
samples:
  - {object: marshmallow_box, pose: upright, pushes: {top: 2, bottom: 1, left: 1, right: 1}}
  - {object: book, pose: flat, pushes: {centre: 1, left: 1, right: 1}}
  - {object: ycb_mustard_bottle, pose: upright, pushes: {bottom: 1}}
start:
  x: [-0.03, 0.03]
  y: [0.74, 0.78]
  yaw_deg: [-5, 5]
push:
  speed: [0.14, 0.16]
  distance_past_contact: [0.10, 0.12]
noise: {model: kinect-v1, scale: 1.0}
