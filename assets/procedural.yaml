# Procedural objects (schema: sim/include/agpush/sim/catalogue.h, "procedural"):
# a box and a cylinder whose size and density each sample draws from its own
# seed stream. Ranges span the household objects agpush pushes: 4-25 cm
# sides, 2-6 cm radius, packaging-to-full-bottle densities.
objects:
  - name: random_box
    kind: box
    procedural: {box: {x: [0.04, 0.25], y: [0.04, 0.25], z: [0.04, 0.25]}, density: [150, 800]}
    friction: 0.4
    restitution: 0.1

  - name: random_cylinder
    kind: bottle
    procedural: {cylinder: {radius: [0.02, 0.06], height: [0.04, 0.25]}, density: [150, 800]}
    friction: 0.4
    restitution: 0.1
    rolling_friction: 0.001
    spinning_friction: 0.001
