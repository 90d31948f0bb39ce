# Pushes of the household test objects of scenarios/household-split.yaml,
# otherwise as scenarios/household.yaml (the fixed test set of the sweep's cells: another seed, other objects). Written by
# assets/tools/make_household_scenario.py: edit that, not this file.
name: household-test
seed: 2027
catalogue: ../assets/household.yaml
mixture:
  count: 5000
  objects:
    - {object: book_5, weight: 1, poses: {rest1: 0.565, rest2: 0.43}}
    - {object: shampoo, weight: 1, poses: {rest1: 0.425, rest2: 0.415}}
    - {object: doraemon_bowl, weight: 1, poses: {rest1: 0.675, rest2: 0.32}}
    - {object: clear_box, weight: 1, poses: {rest1: 0.44, rest2: 0.23, rest3: 0.115, rest4: 0.095, rest5: 0.07}}
    - {object: knife, weight: 1, poses: {rest1: 0.435, rest2: 0.33, rest3: 0.1}}
    - {object: plastic_pear, weight: 1, poses: {rest1: 0.16, rest2: 0.145, rest3: 0.105, rest4: 0.09, rest5: 0.07, rest6: 0.07, rest7: 0.06}}
    - {object: book_holder_2, weight: 1, poses: {rest1: 0.335, rest2: 0.265, rest3: 0.135, rest4: 0.125, rest5: 0.125}}
    - {object: round_plate_4, weight: 1, poses: {rest1: 0.545, rest2: 0.455}}
    - {object: glue_1, weight: 1, poses: {rest1: 0.4, rest2: 0.34, rest3: 0.085, rest4: 0.055, rest5: 0.05}}
    - {object: book_6, weight: 1, poses: {rest1: 0.565, rest2: 0.43}}
    - {object: plastic_banana, weight: 1, poses: {rest1: 0.515, rest2: 0.48}}
    - {object: round_plate_1, weight: 1, poses: {rest1: 0.55, rest2: 0.45}}
    - {object: medium_clamp, weight: 1, poses: {rest1: 0.445, rest2: 0.245, rest3: 0.165, rest4: 0.085}}
    - {object: round_plate_2, weight: 1, poses: {rest1: 0.54, rest2: 0.455}}
    - {object: large_clamp, weight: 1, poses: {rest1: 0.5, rest2: 0.475}}
    - {object: round_plate_3, weight: 1, poses: {rest1: 0.545, rest2: 0.455}}
  categories: {random: 1}
start:
  x: [-0.10, 0.10]
  y: [0.70, 0.82]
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
  mass: [0.8, 1.25]
  scale: [1, 1]
camera:
  height: 0.6
  look_at_distance: 0.75
noise: {model: kinect-v1, scale: 1.0}
