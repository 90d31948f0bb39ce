# Pushes of the household train objects of scenarios/household-split.yaml,
# otherwise as scenarios/household.yaml (the training side; nested subsets of it train the sweep's cells). Written by
# assets/tools/make_household_scenario.py: edit that, not this file.
name: household-train
seed: 2026
catalogue: ../assets/household.yaml
mixture:
  count: 100000
  objects:
    - {object: book_3, weight: 1, poses: {rest1: 0.48, rest2: 0.45}}
    - {object: blue_moon, weight: 1, poses: {rest1: 0.5, rest2: 0.445}}
    - {object: yellow_bowl, weight: 1, poses: {rest1: 0.705, rest2: 0.285}}
    - {object: clear_box_1, weight: 1, poses: {rest1: 0.46, rest2: 0.105, rest3: 0.085}}
    - {object: orange_cup, weight: 1, poses: {rest1: 0.31, rest2: 0.3, rest3: 0.185, rest4: 0.18}}
    - {object: spoon, weight: 1, poses: {rest1: 0.525, rest2: 0.41}}
    - {object: plastic_strawberry, weight: 1, poses: {rest1: 0.15, rest2: 0.08, rest3: 0.075, rest4: 0.06}}
    - {object: pen_container_1, weight: 1, poses: {rest1: 0.31, rest2: 0.235, rest3: 0.215, rest4: 0.17, rest5: 0.065}}
    - {object: square_plate_4, weight: 1, poses: {rest1: 0.555, rest2: 0.445}}
    - {object: phillips_screwdriver, weight: 1, poses: {rest1: 0.1, rest2: 0.085, rest3: 0.08, rest4: 0.07, rest5: 0.055, rest6: 0.05}}
    - {object: book_1, weight: 1, poses: {rest1: 0.48, rest2: 0.45}}
    - {object: repellent, weight: 1, poses: {rest1: 0.44, rest2: 0.415}}
    - {object: soap_dish, weight: 1, poses: {rest1: 0.555, rest2: 0.44}}
    - {object: clear_box_2, weight: 1, poses: {rest1: 0.31, rest2: 0.29, rest3: 0.185, rest4: 0.095, rest5: 0.085}}
    - {object: green_cup, weight: 1, poses: {rest1: 0.31, rest2: 0.3, rest3: 0.185, rest4: 0.18}}
    - {object: fork, weight: 1, poses: {rest1: 0.46, rest3: 0.065}}
    - {object: plastic_peach, weight: 1, poses: {rest1: 0.135, rest2: 0.055}}
    - {object: plate_holder, weight: 1, poses: {rest1: 0.505, rest2: 0.23, rest3: 0.1, rest4: 0.095}}
    - {object: plate, weight: 1, poses: {rest1: 0.52, rest2: 0.475}}
    - {object: blue_marker, weight: 1, poses: {rest1: 0.27, rest2: 0.19, rest3: 0.155, rest4: 0.085, rest5: 0.05, rest6: 0.05}}
    - {object: book_2, weight: 1, poses: {rest1: 0.48, rest2: 0.45}}
    - {object: green_bowl, weight: 1, poses: {rest1: 0.715, rest2: 0.28}}
    - {object: suger_1, weight: 1, poses: {rest1: 0.145, rest2: 0.095, rest3: 0.09, rest4: 0.075, rest5: 0.065}}
    - {object: yellow_cup, weight: 1, poses: {rest1: 0.335, rest2: 0.275, rest3: 0.18, rest4: 0.175}}
    - {object: plastic_lemon, weight: 1, poses: {rest1: 0.095, rest2: 0.08, rest3: 0.065, rest4: 0.065, rest5: 0.05, rest6: 0.05}}
    - {object: book_holder_1, weight: 1, poses: {rest1: 0.33, rest2: 0.25, rest3: 0.245, rest4: 0.095, rest5: 0.06}}
    - {object: square_plate_1, weight: 1, poses: {rest1: 0.55, rest2: 0.445}}
    - {object: scissors, weight: 1, poses: {rest1: 0.475, rest2: 0.475}}
    - {object: bowl, weight: 1, poses: {rest1: 0.635, rest2: 0.36}}
    - {object: potato_chip_2, weight: 1, poses: {rest1: 0.135, rest2: 0.085, rest3: 0.08, rest4: 0.08, rest5: 0.075, rest6: 0.065, rest7: 0.055}}
    - {object: plastic_plum, weight: 1, poses: {rest1: 0.185}}
    - {object: book_holder_3, weight: 1, poses: {rest1: 0.34, rest2: 0.165, rest3: 0.16, rest4: 0.16, rest5: 0.155}}
    - {object: blue_plate, weight: 1, poses: {rest1: 0.55, rest2: 0.45}}
    - {object: poker_1, weight: 1, poses: {rest1: 0.435, rest2: 0.375, rest3: 0.095}}
    - {object: sugar_box, weight: 1, poses: {rest1: 0.405, rest2: 0.375, rest3: 0.14, rest4: 0.05}}
    - {object: plastic_apple, weight: 1, poses: {rest1: 0.145, rest2: 0.09}}
    - {object: square_plate_2, weight: 1, poses: {rest1: 0.555, rest2: 0.445}}
    - {object: mini_claw_hammer_1, weight: 1, poses: {rest1: 0.475, rest2: 0.4}}
    - {object: potato_chip_1, weight: 1, poses: {rest1: 0.1, rest2: 0.095, rest3: 0.095, rest4: 0.09, rest5: 0.065, rest6: 0.06, rest7: 0.06, rest8: 0.055}}
    - {object: plastic_orange, weight: 1, poses: {rest1: 0.145, rest2: 0.1, rest3: 0.09, rest4: 0.085, rest5: 0.07, rest6: 0.06}}
    - {object: square_plate_3, weight: 1, poses: {rest1: 0.555, rest2: 0.445}}
    - {object: small_clamp, weight: 1, poses: {rest1: 0.485, rest2: 0.45}}
    - {object: suger_2, weight: 1, poses: {rest1: 0.08, rest2: 0.07, rest3: 0.065, rest4: 0.06}}
    - {object: doraemon_plate, weight: 1, poses: {rest1: 0.535, rest2: 0.465}}
    - {object: stapler_1, weight: 1, poses: {rest1: 0.315, rest2: 0.22, rest3: 0.19, rest4: 0.15, rest5: 0.065}}
    - {object: grey_plate, weight: 1, poses: {rest1: 0.56, rest2: 0.44}}
    - {object: glue_2, weight: 1, poses: {rest1: 0.41, rest2: 0.305, rest3: 0.075, rest4: 0.06, rest5: 0.06}}
    - {object: red_marker, weight: 1, poses: {rest1: 0.185, rest2: 0.125, rest3: 0.095, rest4: 0.065, rest5: 0.065, rest6: 0.06, rest7: 0.055, rest8: 0.055, rest9: 0.055, rest10: 0.05}}
    - {object: correction_fluid, weight: 1, poses: {rest1: 0.465, rest2: 0.45}}
    - {object: extra_large_clamp, weight: 1, poses: {rest1: 0.5, rest2: 0.48}}
    - {object: black_marker, weight: 1, poses: {rest1: 0.225, rest2: 0.18, rest3: 0.135, rest4: 0.12, rest5: 0.1, rest6: 0.07, rest7: 0.06}}
    - {object: remote_controller_2, weight: 1, poses: {rest1: 0.495, rest2: 0.465}}
    - {object: large_marker, weight: 1, poses: {rest1: 0.15, rest2: 0.125, rest3: 0.095, rest4: 0.08, rest5: 0.075, rest6: 0.065, rest7: 0.055, rest8: 0.055, rest9: 0.055}}
    - {object: power_drill, weight: 1, poses: {rest1: 0.51, rest2: 0.41}}
    - {object: flat_screwdriver, weight: 1, poses: {rest1: 0.115, rest2: 0.105, rest3: 0.085, rest4: 0.06, rest5: 0.055, rest6: 0.05, rest7: 0.05}}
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
