# Boxes and cylinders of random size (assets/procedural.yaml): each sample
# draws its dimensions and density from its own seed stream, so samples.csv
# has dim_x, dim_y, dim_z (a cylinder: radius, height, empty). A box on each
# of its three face pairs, a cylinder upright and lying; random push lines;
# the paper's camera and kinect-v1 noise.
name: procedural
seed: 2027
catalogue: ../assets/procedural.yaml
mixture:
  count: 10000
  objects:
    - {object: random_box, weight: 2, poses: {z_up: 1, y_up: 1, x_up: 1}}
    - {object: random_cylinder, weight: 1, poses: {upright: 2, lying: 1}}
  categories: {random: 1}
start:
  x: [-0.10, 0.10]
  y: [0.72, 0.82]
  yaw_deg: [-180, 180]
push:
  speed: [0.10, 0.20]
  distance_past_contact: [0.08, 0.14]
  approach_distance: 0.03
  direction_jitter_deg: 5
  lateral_jitter: 0.01
  vertical_jitter: 0.01
  tracker_jitter: 0.0005
randomisation:
  friction: [0.75, 1.25]
  mass: [1, 1]
  scale: [1, 1]
camera:
  height: 0.6
  look_at_distance: 0.75
noise: {model: kinect-v1, scale: 1.0}
