# The object catalogue (schema: sim/include/agpush/sim/catalogue.h; values and
# sources: assets/README.md). Mesh paths are relative to this file. Mesh
# frames: metres, +z up, origin at the base centre for the generated meshes.
# friction is the object-table Coulomb coefficient; rpy is URDF's (radians),
# rpy_deg for poses is in degrees; the start yaw is applied after the pose.
objects:
  # The six objects of the paper's Table I (meshes from assets/tools/make_meshes.py).
  - name: book
    visual_mesh: meshes/book.obj
    mass: 0.5
    friction: 0.35
    restitution: 0.1
    poses:
      - {name: flat, rpy_deg: [0, 0, 0], can_topple: false}

  - name: marshmallow_box
    visual_mesh: meshes/marshmallow_box.obj
    mass: 0.15
    friction: 0.35
    restitution: 0.1
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
      - {name: side, rpy_deg: [0, 90, 0], can_topple: true}
      - {name: flat, rpy_deg: [90, 0, 0], can_topple: false}

  - name: cookie_pack
    visual_mesh: meshes/cookie_pack.obj
    mass: 0.2
    friction: 0.3
    restitution: 0.05
    poses:
      - {name: flat, rpy_deg: [0, 0, 0], can_topple: false}

  - name: biscuit_box
    visual_mesh: meshes/biscuit_box.obj
    mass: 0.25
    friction: 0.3
    restitution: 0.1
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
      - {name: side, rpy_deg: [0, 90, 0], can_topple: true}
      - {name: flat, rpy_deg: [90, 0, 0], can_topple: false}

  - name: yoghurt_bottle
    visual_mesh: meshes/yoghurt_bottle.obj
    collision_mesh: meshes/yoghurt_bottle_collision.obj
    mass: 0.5
    friction: 0.3
    restitution: 0.2
    rolling_friction: 0.001
    spinning_friction: 0.001
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}

  - name: coffee_cup
    visual_mesh: meshes/coffee_cup.obj
    collision_mesh: meshes/coffee_cup_collision.obj
    convex_pieces: true
    mass: 0.32
    friction: 0.45
    restitution: 0.2
    # No rolling friction: Bullet's makes a resting compound creep ~0.1 mm/s,
    # and the handle keeps a toppled mug from rolling anyway.
    spinning_friction: 0.001
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}

  # YCB objects (assets/ycb/ATTRIBUTION.md). mass, friction (lateral_friction),
  # rolling/spinning friction and the visual/collision origins are copied from
  # each model.urdf; the URDF mass wins over any estimate. Its inertia (a 1e-3
  # placeholder) and inertial origin are not used: both come from the
  # collision mesh at uniform density.
  - name: ycb_cracker_box
    visual_mesh: ycb/YcbCrackerBox/textured_simple_reoriented.obj
    collision_mesh: ycb/YcbCrackerBox/collision_vhacd.obj
    convex_pieces: true
    mass: 0.411
    friction: 0.5
    restitution: 0.1
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
      - {name: side, rpy_deg: [90, 0, 0], can_topple: true}
      - {name: flat, rpy_deg: [0, 90, 0], can_topple: false}

  - name: ycb_gelatin_box
    visual_mesh: ycb/YcbGelatinBox/textured_simple_reoriented.obj
    collision_mesh: ycb/YcbGelatinBox/collision_vhacd.obj
    convex_pieces: true
    mass: 0.097
    friction: 0.3
    restitution: 0.1
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
      # Turns the box's 28 mm axis (at -47.99 deg in the mesh's xy plane) vertical.
      - {name: flat, rpy_deg: [90, 42.01, 90], can_topple: false}

  - name: ycb_mustard_bottle
    visual_mesh: ycb/YcbMustardBottle/textured_simple_reoriented.obj
    collision_mesh: ycb/YcbMustardBottle/collision_vhacd.obj
    convex_pieces: true
    mass: 0.603
    friction: 0.8
    restitution: 0.1
    rolling_friction: 0.001
    spinning_friction: 0.001
    visual_origin: {xyz: [0, 0, 0], rpy: [0, 0, 1.57]}
    collision_origin: {xyz: [0, 0, 0], rpy: [0, 0, 1.57]}
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}

  - name: ycb_tomato_soup_can
    visual_mesh: ycb/YcbTomatoSoupCan/textured_simple_reoriented.obj
    collision_mesh: ycb/YcbTomatoSoupCan/collision_vhacd.obj
    convex_pieces: true
    mass: 0.349
    friction: 0.8
    restitution: 0.1
    rolling_friction: 0.001
    spinning_friction: 0.001
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
      # On its side, its axis along x: a push along +y rolls it.
      - {name: lying, rpy_deg: [0, 90, 0], can_topple: false}

  # Round objects for the optional `roll` outcome (scenarios/round.yaml;
  # meshes from assets/tools/make_meshes.py). Rolling friction [m] stops a
  # roll within a few centimetres, as a cloth-covered table does.
  - name: cylinder
    visual_mesh: meshes/cylinder.obj
    mass: 0.35
    friction: 0.5
    restitution: 0.1
    rolling_friction: 0.001
    spinning_friction: 0.001
    poses:
      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
      - {name: lying, rpy_deg: [0, 90, 0], can_topple: false}

  - name: ball
    visual_mesh: meshes/ball.obj
    mass: 0.058
    friction: 0.5
    restitution: 0.3
    rolling_friction: 0.001
    spinning_friction: 0.001
    poses:
      - {name: resting, rpy_deg: [0, 0, 0], can_topple: false}
