# A large randomised set over the six paper objects and the four scanned YCB
# objects: any resting pose, any push category, yaw all round, and
# domain randomisation of friction, mass and size. 10 000 samples by default
# (`agpush generate --count N` takes the first N).
name: random
seed: 2024
catalogue: ../assets/objects.yaml
mixture:
  count: 10000
  objects:
    - {object: book, weight: 1, poses: {flat: 1}}
    - {object: cookie_pack, weight: 1, poses: {flat: 1}}
    - {object: marshmallow_box, weight: 1, poses: {upright: 2, side: 1, flat: 1}}
    - {object: biscuit_box, weight: 1, poses: {upright: 2, side: 1, flat: 1}}
    - {object: yoghurt_bottle, weight: 1, poses: {upright: 1}}
    - {object: coffee_cup, weight: 1, poses: {upright: 1}}
    - {object: ycb_cracker_box, weight: 1, poses: {upright: 2, side: 1, flat: 1}}
    - {object: ycb_gelatin_box, weight: 1, poses: {upright: 1, flat: 1}}
    - {object: ycb_mustard_bottle, weight: 1, poses: {upright: 1}}
    - {object: ycb_tomato_soup_can, weight: 1, poses: {upright: 1}}
  categories: {top: 1, bottom: 1, left: 1, right: 1, centre: 1}
start:
  x: [-0.12, 0.12]
  y: [0.70, 0.85]
  yaw_deg: [-180, 180]
push:
  speed: [0.10, 0.20]
  distance_past_contact: [0.10, 0.15]
  approach_distance: 0.03
  direction_jitter_deg: 5
  lateral_jitter: 0.01
  vertical_jitter: 0.01
  tracker_jitter: 0.0005
randomisation:
  friction: [0.8, 1.2]
  mass: [0.8, 1.2]
  scale: [0.9, 1.1]
camera:
  height: 0.6
  look_at_distance: 0.75
noise: {model: kinect-v1, scale: 1.0}
