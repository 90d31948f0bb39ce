# The household objects with a usable pose, split about four to one into
# training and test objects for learning on objects never seen in training
# (README "Learning on unseen objects"). Scans of one shape (a colour
# variant, a second copy: same kind, volume and principal inertias within
# 6 %) form a `group` and stay on one side, so no test shape is in training
# under another name. In each kind, round(groups / 5) groups, at least one,
# go to test when the kind has two groups or more (a kind of one shape, as
# the three cups, trains only); which ones is fixed by a hash of the group's
# name. Training objects are listed in their nesting order (a sweep's first
# N objects): round-robin over the kinds, so that the first few already
# cover many kinds. Written by assets/tools/make_household_scenario.py: edit
# that, not this file.
catalogue: ../assets/household.yaml
objects:
  - {object: book_3, kind: book, side: train, group: book_1}
  - {object: blue_moon, kind: bottle, side: train, group: blue_moon}
  - {object: yellow_bowl, kind: bowl, side: train, group: green_bowl}
  - {object: clear_box_1, kind: box, side: train, group: clear_box_1}
  - {object: orange_cup, kind: cup, side: train, group: green_cup}
  - {object: spoon, kind: cutlery, side: train, group: spoon}
  - {object: plastic_strawberry, kind: fruit, side: train, group: plastic_strawberry}
  - {object: pen_container_1, kind: other, side: train, group: pen_container_1}
  - {object: square_plate_4, kind: plate, side: train, group: square_plate_1}
  - {object: phillips_screwdriver, kind: tool, side: train, group: flat_screwdriver}
  - {object: book_1, kind: book, side: train, group: book_1}
  - {object: repellent, kind: bottle, side: train, group: repellent}
  - {object: soap_dish, kind: bowl, side: train, group: soap_dish}
  - {object: clear_box_2, kind: box, side: train, group: clear_box_2}
  - {object: green_cup, kind: cup, side: train, group: green_cup}
  - {object: fork, kind: cutlery, side: train, group: fork}
  - {object: plastic_peach, kind: fruit, side: train, group: plastic_peach}
  - {object: plate_holder, kind: other, side: train, group: plate_holder}
  - {object: plate, kind: plate, side: train, group: plate}
  - {object: blue_marker, kind: tool, side: train, group: black_marker}
  - {object: book_2, kind: book, side: train, group: book_1}
  - {object: green_bowl, kind: bowl, side: train, group: green_bowl}
  - {object: suger_1, kind: box, side: train, group: suger_1}
  - {object: yellow_cup, kind: cup, side: train, group: green_cup}
  - {object: plastic_lemon, kind: fruit, side: train, group: plastic_lemon}
  - {object: book_holder_1, kind: other, side: train, group: book_holder_1}
  - {object: square_plate_1, kind: plate, side: train, group: square_plate_1}
  - {object: scissors, kind: tool, side: train, group: scissors}
  - {object: bowl, kind: bowl, side: train, group: bowl}
  - {object: potato_chip_2, kind: box, side: train, group: potato_chip_1}
  - {object: plastic_plum, kind: fruit, side: train, group: plastic_plum}
  - {object: book_holder_3, kind: other, side: train, group: book_holder_3}
  - {object: blue_plate, kind: plate, side: train, group: blue_plate}
  - {object: poker_1, kind: tool, side: train, group: poker_1}
  - {object: sugar_box, kind: box, side: train, group: sugar_box}
  - {object: plastic_apple, kind: fruit, side: train, group: plastic_apple}
  - {object: square_plate_2, kind: plate, side: train, group: square_plate_1}
  - {object: mini_claw_hammer_1, kind: tool, side: train, group: mini_claw_hammer_1}
  - {object: potato_chip_1, kind: box, side: train, group: potato_chip_1}
  - {object: plastic_orange, kind: fruit, side: train, group: plastic_orange}
  - {object: square_plate_3, kind: plate, side: train, group: square_plate_1}
  - {object: small_clamp, kind: tool, side: train, group: small_clamp}
  - {object: suger_2, kind: box, side: train, group: suger_2}
  - {object: doraemon_plate, kind: plate, side: train, group: doraemon_plate}
  - {object: stapler_1, kind: tool, side: train, group: stapler_1}
  - {object: grey_plate, kind: plate, side: train, group: grey_plate}
  - {object: glue_2, kind: tool, side: train, group: glue_2}
  - {object: red_marker, kind: tool, side: train, group: black_marker}
  - {object: correction_fluid, kind: tool, side: train, group: correction_fluid}
  - {object: extra_large_clamp, kind: tool, side: train, group: extra_large_clamp}
  - {object: black_marker, kind: tool, side: train, group: black_marker}
  - {object: remote_controller_2, kind: tool, side: train, group: remote_controller_2}
  - {object: large_marker, kind: tool, side: train, group: large_marker}
  - {object: power_drill, kind: tool, side: train, group: power_drill}
  - {object: flat_screwdriver, kind: tool, side: train, group: flat_screwdriver}
  - {object: book_5, kind: book, side: test, group: book_5}
  - {object: shampoo, kind: bottle, side: test, group: shampoo}
  - {object: doraemon_bowl, kind: bowl, side: test, group: doraemon_bowl}
  - {object: clear_box, kind: box, side: test, group: clear_box}
  - {object: knife, kind: cutlery, side: test, group: knife}
  - {object: plastic_pear, kind: fruit, side: test, group: plastic_pear}
  - {object: book_holder_2, kind: other, side: test, group: book_holder_2}
  - {object: round_plate_4, kind: plate, side: test, group: round_plate_1}
  - {object: glue_1, kind: tool, side: test, group: glue_1}
  - {object: book_6, kind: book, side: test, group: book_5}
  - {object: plastic_banana, kind: fruit, side: test, group: plastic_banana}
  - {object: round_plate_1, kind: plate, side: test, group: round_plate_1}
  - {object: medium_clamp, kind: tool, side: test, group: medium_clamp}
  - {object: round_plate_2, kind: plate, side: test, group: round_plate_1}
  - {object: large_clamp, kind: tool, side: test, group: large_clamp}
  - {object: round_plate_3, kind: plate, side: test, group: round_plate_1}
