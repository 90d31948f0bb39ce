# Written by `agpush catalogue import ../shared/data/household --exclude cracker_box,gelatin_box --mesh-dir assets/household --out assets/household.yaml` (pipeline/catalogue/catalogue_import.h):
# mass from the solid's volume, resting poses from random drops, visibility at the default camera.
objects:
  - name: black_marker
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/black_marker/visual.obj
    collision_mesh: household/black_marker/collision.obj
    convex_pieces: true
    mass: 0.0136550929
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.73101858e-05, center_of_mass: [-0.00188293356, 0.000351515767, 0.000168265786],
            inertia_per_kg: [3.0636907e-05, 0.00164551889, 0.00164582313, -8.29340939e-06, -3.19140475e-06, 1.32957348e-07]}
    poses:
      - {name: rest1, rpy_deg: [-104.093269, 0.0436718609, 0.210298349], can_topple: true, probability: 0.225, drops: 45}
      - {name: rest2, rpy_deg: [166.663093, 0.209517092, 0.666461175], can_topple: true, probability: 0.18, drops: 36}
      - {name: rest3, rpy_deg: [44.7241358, 0.733574861, -0.523443636], can_topple: true, probability: 0.135, drops: 27}
      - {name: rest4, rpy_deg: [-149.794517, 0.0015626733, 0.621936257], can_topple: true, probability: 0.12, drops: 24}
      - {name: rest5, rpy_deg: [-2.22802833, 0.387242353, -0.692811395], can_topple: true, probability: 0.1, drops: 20}
      - {name: rest6, rpy_deg: [88.558034, 0.713161485, -0.0597377618], can_topple: true, probability: 0.07, drops: 14}
      - {name: rest7, rpy_deg: [-20.5409696, 0.226642816, -0.636039692], can_topple: true, probability: 0.06, drops: 12}
  - name: blue_marker
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/blue_marker/visual.obj
    collision_mesh: household/blue_marker/collision.obj
    convex_pieces: true
    mass: 0.013700907
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.74018141e-05, center_of_mass: [0.00173491036, -2.68492631e-05, 0.000114260853],
            inertia_per_kg: [3.0684851e-05, 0.00163792314, 0.00163817964, 4.44947596e-06, 4.24964743e-06, -9.7628258e-08]}
    poses:
      - {name: rest1, rpy_deg: [170.196674, -0.200426867, -0.58361216], can_topple: true, probability: 0.27, drops: 54}
      - {name: rest2, rpy_deg: [-21.0594415, -0.218612598, 0.556337731], can_topple: true, probability: 0.19, drops: 38}
      - {name: rest3, rpy_deg: [-106.403632, -0.0175194044, -0.15028521], can_topple: true, probability: 0.155, drops: 31}
      - {name: rest4, rpy_deg: [34.6138048, -0.501911674, 0.475267996], can_topple: true, probability: 0.085, drops: 17}
      - {name: rest5, rpy_deg: [-76.8779612, 0.329389492, 0.150447023], can_topple: true, probability: 0.05, drops: 10}
      - {name: rest6, rpy_deg: [13.8426866, -0.510932645, 0.568156607], can_topple: true, probability: 0.05, drops: 10}
  - name: blue_moon
    # 20000 visual triangles, 3000 kept
    kind: bottle
    visual_mesh: household/blue_moon/visual.obj
    collision_mesh: household/blue_moon/collision.obj
    convex_pieces: true
    mass: 0.412936913
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000825873827, center_of_mass: [0.000466409866, -0.000238391983, -0.0169141342],
            inertia_per_kg: [0.00430847622, 0.00459128557, 0.00064429971, -7.09519987e-06, -4.44376978e-05, 2.27990637e-05]}
    poses:
      - {name: rest1, rpy_deg: [-90.0013895, -0.0270524466, -89.4723179], can_topple: true, probability: 0.5, drops: 100}
      - {name: rest2, rpy_deg: [89.7337538, 2.61664835, 89.474199], can_topple: true, probability: 0.445, drops: 89}
  - name: blue_plate
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/blue_plate/visual.obj
    collision_mesh: household/blue_plate/collision.obj
    convex_pieces: true
    mass: 0.0233855798
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.67711597e-05, center_of_mass: [-0.00863325558, -0.00350737276, -0.00522229946],
            inertia_per_kg: [0.00262210963, 0.00257139108, 0.00510799606, 2.37693682e-05, -5.57206831e-06, -4.35646917e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.000231877007, 0.000155105055, -24.8646895], can_topple: false, probability: 0.55, drops: 110}
      - {name: rest2, rpy_deg: [-179.612529, 0.157596478, 24.8188054], can_topple: false, probability: 0.45, drops: 90}
  - name: book_1
    # 166 visual triangles, 166 kept
    kind: book
    visual_mesh: household/book_1/visual.obj
    collision_mesh: household/book_1/collision.obj
    convex_pieces: true
    mass: 0.911731124
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.00182346225, center_of_mass: [-1.9967556e-06, 0.0212855199, 0.000172000378],
            inertia_per_kg: [0.00242939403, 0.00802455555, 0.0058889831, 0, 0, 0]}
    poses:
      - {name: rest1, rpy_deg: [89.9996557, -1.64198492e-05, 0], can_topple: false, probability: 0.48, drops: 96}
      - {name: rest2, rpy_deg: [-89.9999743, -1.86418547e-05, 0], can_topple: false, probability: 0.45, drops: 90}
  - name: book_2
    # 166 visual triangles, 166 kept
    kind: book
    visual_mesh: household/book_2/visual.obj
    collision_mesh: household/book_2/collision.obj
    convex_pieces: true
    mass: 0.911731124
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.00182346225, center_of_mass: [-1.9967556e-06, 0.0212855199, 0.000172000378],
            inertia_per_kg: [0.00242939403, 0.00802455555, 0.0058889831, 0, 0, 0]}
    poses:
      - {name: rest1, rpy_deg: [89.9996557, -1.64198492e-05, 0], can_topple: false, probability: 0.48, drops: 96}
      - {name: rest2, rpy_deg: [-89.9999743, -1.86418547e-05, 0], can_topple: false, probability: 0.45, drops: 90}
  - name: book_3
    # 166 visual triangles, 166 kept
    kind: book
    visual_mesh: household/book_3/visual.obj
    collision_mesh: household/book_3/collision.obj
    convex_pieces: true
    mass: 0.911731124
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.00182346225, center_of_mass: [-1.9967556e-06, 0.0212855199, 0.000172000378],
            inertia_per_kg: [0.00242939403, 0.00802455555, 0.0058889831, 0, 0, 0]}
    poses:
      - {name: rest1, rpy_deg: [89.9996557, -1.64198492e-05, 0], can_topple: false, probability: 0.48, drops: 96}
      - {name: rest2, rpy_deg: [-89.9999743, -1.86418547e-05, 0], can_topple: false, probability: 0.45, drops: 90}
  - name: book_5
    # 952 visual triangles, 952 kept
    kind: book
    visual_mesh: household/book_5/visual.obj
    collision_mesh: household/book_5/collision.obj
    convex_pieces: true
    mass: 0.732765198
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.0014655304, center_of_mass: [0.00223069157, 0.000341884524, 5.80732776e-06],
            inertia_per_kg: [0.00569605525, 0.00754840965, 0.00208297208, -3.11384323e-08, -4.44409994e-07, 2.85263328e-08]}
    poses:
      - {name: rest1, rpy_deg: [90.0000117, 0.0166132828, 90], can_topple: false, probability: 0.565, drops: 113}
      - {name: rest2, rpy_deg: [-89.999997, 0.000443155398, -90], can_topple: false, probability: 0.43, drops: 86}
  - name: book_6
    # 952 visual triangles, 952 kept
    kind: book
    visual_mesh: household/book_6/visual.obj
    collision_mesh: household/book_6/collision.obj
    convex_pieces: true
    mass: 0.732765198
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.0014655304, center_of_mass: [0.00223069157, 0.000341884524, 5.80732776e-06],
            inertia_per_kg: [0.00569605525, 0.00754840965, 0.00208297208, -3.11384323e-08, -4.44409994e-07, 2.85263328e-08]}
    poses:
      - {name: rest1, rpy_deg: [90.0000117, 0.0166132828, 90], can_topple: false, probability: 0.565, drops: 113}
      - {name: rest2, rpy_deg: [-89.999997, 0.000443155398, -90], can_topple: false, probability: 0.43, drops: 86}
  - name: book_holder_1
    # 116 visual triangles, 116 kept
    kind: other
    visual_mesh: household/book_holder_1/visual.obj
    collision_mesh: household/book_holder_1/collision.obj
    convex_pieces: true
    mass: 0.296091984
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000592183967, center_of_mass: [0.010415669, 0.00791620737, 0.0492249884],
            inertia_per_kg: [0.0054053336, 0.00867473098, 0.00916821178, 0.000314084997, -0.0002958177, -0.000519479375]}
    poses:
      - {name: rest1, rpy_deg: [0.00052235701, 0.000362031187, 7.36810094], can_topple: true, probability: 0.33, drops: 66}
      - {name: rest2, rpy_deg: [92.2477353, -0.00158564096, 1.19931274], can_topple: true, probability: 0.25, drops: 50}
      - {name: rest3, rpy_deg: [-90.0003608, 3.88286156e-05, -1.47309486], can_topple: true, probability: 0.245, drops: 49}
      - {name: rest4, rpy_deg: [179.976108, 88.4469831, 123.07569], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest5, rpy_deg: [-179.953562, -88.4445006, -122.498624], can_topple: true, probability: 0.06, drops: 12}
  - name: book_holder_2
    # 808 visual triangles, 808 kept
    kind: other
    visual_mesh: household/book_holder_2/visual.obj
    collision_mesh: household/book_holder_2/collision.obj
    convex_pieces: true
    mass: 0.17265709
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.00034531418, center_of_mass: [-1.03017071e-08, -0.0207175485, 0.106122129],
            inertia_per_kg: [0.014139824, 0.00912520106, 0.00861121403, 0, 1.17313648e-09, 0.00294459873]}
    poses:
      - {name: rest1, rpy_deg: [102.446872, 89.9997621, 127.561457], can_topple: false, probability: 0.335, drops: 67}
      - {name: rest2, rpy_deg: [-129.496084, -89.9997988, 104.381516], can_topple: false, probability: 0.265, drops: 53}
      - {name: rest3, rpy_deg: [90.0000216, 1.2900877e-05, 89.1290453], can_topple: true, probability: 0.135, drops: 27}
      - {name: rest4, rpy_deg: [-141.007112, 0.00780660028, 88.7483966], can_topple: true, probability: 0.125, drops: 25}
      - {name: rest5, rpy_deg: [0.000105210201, -0.000167584597, -86.5828346], can_topple: true, probability: 0.125, drops: 25}
  - name: book_holder_3
    # 20000 visual triangles, 3000 kept
    kind: other
    visual_mesh: household/book_holder_3/visual.obj
    collision_mesh: household/book_holder_3/collision.obj
    convex_pieces: true
    mass: 0.0126328569
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.52657138e-05, center_of_mass: [0.0251040082, 0.000442068941, -0.0242929206],
            inertia_per_kg: [0.00424294116, 0.0038858019, 0.00201129243, -6.1859569e-06, -0.0003844621, 2.22399098e-05]}
    poses:
      - {name: rest1, rpy_deg: [174.599133, 75.8673126, 171.22711], can_topple: true, probability: 0.34, drops: 68}
      - {name: rest2, rpy_deg: [-89.9938203, -21.093085, 98.4555622], can_topple: true, probability: 0.165, drops: 33}
      - {name: rest3, rpy_deg: [89.6718906, -23.8697033, -96.6557946], can_topple: true, probability: 0.16, drops: 32}
      - {name: rest4, rpy_deg: [-0.355620416, -0.145938192, 75.4190708], can_topple: true, probability: 0.16, drops: 32}
      - {name: rest5, rpy_deg: [-179.002972, -55.5644196, -179.175714], can_topple: true, probability: 0.155, drops: 31}
  - name: bowl
    # 16384 visual triangles, 3000 kept
    kind: bowl
    visual_mesh: household/bowl/visual.obj
    collision_mesh: household/bowl/collision.obj
    convex_pieces: true
    mass: 0.0484056974
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 9.68113949e-05, center_of_mass: [0.000260403547, -0.000673010979, -0.00112813494],
            inertia_per_kg: [0.00225655021, 0.00225780549, 0.00383595502, 2.42205103e-05, -1.65129928e-06, 3.64779627e-05]}
    poses:
      - {name: rest1, rpy_deg: [9.83954107e-05, -0.00019496843, -40.5656775], can_topple: false, probability: 0.635, drops: 127}
      - {name: rest2, rpy_deg: [-179.486849, 0.039107829, 40.6001344], can_topple: false, probability: 0.36, drops: 72}
  - name: clear_box
    # visual mesh textured.obj is missing; using visual.ply
    # 20000 visual triangles, 2845 kept
    kind: box
    visual_mesh: household/clear_box/visual.obj
    collision_mesh: household/clear_box/collision.obj
    convex_pieces: true
    mass: 0.093564525
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.00018712905, center_of_mass: [0.000251824742, 0.00252383433, -0.011002881],
            inertia_per_kg: [0.00564228262, 0.00350151534, 0.00787922517, -7.21528998e-05, 3.76232654e-05, -3.51765331e-05]}
    poses:
      - {name: rest1, rpy_deg: [-6.38677046e-07, 0.000227475537, 88.5889415], can_topple: true, probability: 0.44, drops: 88}
      - {name: rest2, rpy_deg: [-179.93668, 12.5628515, 91.4639108], can_topple: true, probability: 0.23, drops: 46}
      - {name: rest3, rpy_deg: [-0.724243875, 83.6705487, -90.4927725], can_topple: true, probability: 0.115, drops: 23}
      - {name: rest4, rpy_deg: [-0.103284351, -84.0308743, 89.6985595], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest5, rpy_deg: [179.951487, -21.7545885, 91.0374895], can_topple: true, probability: 0.07, drops: 14}
  - name: clear_box_1
    # visual mesh textured.obj is missing; using visual.ply
    # dropped a pose of 40 drops tilts 10.5574712 deg within 1 s when placed
    # dropped a pose of 20 drops tilts 2.22774468 deg within 1 s when placed
    # 20000 visual triangles, 2845 kept
    kind: box
    visual_mesh: household/clear_box_1/visual.obj
    collision_mesh: household/clear_box_1/collision.obj
    convex_pieces: true
    mass: 0.748331883
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.00149666377, center_of_mass: [0.000492551366, 0.00498047497, -0.0221702092],
            inertia_per_kg: [0.0225408605, 0.0140155203, 0.0315112039, -0.000271841129, 0.000141363882, -0.000152440935]}
    poses:
      - {name: rest1, rpy_deg: [-1.21540368e-05, -1.48529167e-05, 87.8627917], can_topple: true, probability: 0.46, drops: 92}
      - {name: rest2, rpy_deg: [-0.739639519, 83.6729139, -90.4774789], can_topple: true, probability: 0.105, drops: 21}
      - {name: rest3, rpy_deg: [-0.00716402733, -84.0617292, 89.4842069], can_topple: true, probability: 0.085, drops: 17}
  - name: clear_box_2
    # 15036 visual triangles, 2999 kept
    kind: box
    visual_mesh: household/clear_box_2/visual.obj
    collision_mesh: household/clear_box_2/collision.obj
    convex_pieces: true
    mass: 0.0982030972
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.000196406194, center_of_mass: [-0.001973354, 0.00171657788, -0.0122181352],
            inertia_per_kg: [0.00330516624, 0.00440298313, 0.0055954991, 1.15287697e-06, -0.000118428409, -0.000381292887]}
    poses:
      - {name: rest1, rpy_deg: [0.00054844514, -0.000212623101, 1.37907122], can_topple: true, probability: 0.31, drops: 62}
      - {name: rest2, rpy_deg: [157.739051, -0.0200755246, 6.11414716], can_topple: true, probability: 0.29, drops: 58}
      - {name: rest3, rpy_deg: [-94.6221621, 0.0128999632, -6.58392503], can_topple: true, probability: 0.185, drops: 37}
      - {name: rest4, rpy_deg: [179.993989, -85.9147034, -103.88012], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest5, rpy_deg: [177.341513, 85.9684746, 100.709952], can_topple: true, probability: 0.085, drops: 17}
  - name: correction_fluid
    # 19999 visual triangles, 2997 kept
    kind: tool
    visual_mesh: household/correction_fluid/visual.obj
    collision_mesh: household/correction_fluid/collision.obj
    convex_pieces: true
    mass: 0.0177814588
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 3.55629176e-05, center_of_mass: [-0.00014385273, -0.00117538838, -0.00162828123],
            inertia_per_kg: [0.00096858074, 6.04259227e-05, 0.000994291119, -1.46214239e-05, 5.939844e-07, 9.47310129e-06]}
    poses:
      - {name: rest1, rpy_deg: [-176.920215, 1.27723773, -90.9516386], can_topple: true, probability: 0.465, drops: 93}
      - {name: rest2, rpy_deg: [-0.422497646, -0.795418677, -88.9762713], can_topple: true, probability: 0.45, drops: 90}
  - name: doraemon_bowl
    # 19996 visual triangles, 2990 kept
    kind: bowl
    visual_mesh: household/doraemon_bowl/visual.obj
    collision_mesh: household/doraemon_bowl/collision.obj
    convex_pieces: true
    mass: 0.0496926985
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 9.9385397e-05, center_of_mass: [-0.0148515314, 0.000473684006, -0.00205919221],
            inertia_per_kg: [0.00140780902, 0.00182168723, 0.00267873174, 1.42252662e-05, -0.000132780957, 7.05999461e-06]}
    poses:
      - {name: rest1, rpy_deg: [0.465309047, 0.509416262, 2.64967028], can_topple: false, probability: 0.675, drops: 135}
      - {name: rest2, rpy_deg: [-179.375759, -0.560673977, -2.70357629], can_topple: false, probability: 0.32, drops: 64}
  - name: doraemon_plate
    # 20000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/doraemon_plate/visual.obj
    collision_mesh: household/doraemon_plate/collision.obj
    convex_pieces: true
    mass: 0.0254988039
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.09976078e-05, center_of_mass: [0.00214140349, -0.005152048, -0.00320296599],
            inertia_per_kg: [0.00198236758, 0.00339414473, 0.00533742613, -8.48816229e-05, -2.4285935e-05, 1.99673863e-05]}
    poses:
      - {name: rest1, rpy_deg: [0.0105243057, 0.00569428302, 6.01989927], can_topple: false, probability: 0.535, drops: 107}
      - {name: rest2, rpy_deg: [-179.044733, -0.209259882, -6.02754911], can_topple: false, probability: 0.465, drops: 93}
  - name: extra_large_clamp
    # 16384 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/extra_large_clamp/visual.obj
    collision_mesh: household/extra_large_clamp/collision.obj
    convex_pieces: true
    mass: 0.0609148625
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000121829725, center_of_mass: [0.00542131307, -0.000286579607, 0.000564431909],
            inertia_per_kg: [0.00145636373, 0.00248814046, 0.00380837618, -1.16227338e-05, -5.62299473e-07, -2.12946623e-05]}
    poses:
      - {name: rest1, rpy_deg: [179.985894, -0.00475951559, -1.21785252], can_topple: false, probability: 0.5, drops: 100}
      - {name: rest2, rpy_deg: [-1.79279807, -0.516308913, 1.19038389], can_topple: false, probability: 0.48, drops: 96}
  - name: flat_screwdriver
    # dropped a pose of 13 drops tilts 3.82973727 deg within 1 s when placed
    # 16384 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/flat_screwdriver/visual.obj
    collision_mesh: household/flat_screwdriver/collision.obj
    convex_pieces: true
    mass: 0.0381081391
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 7.62162782e-05, center_of_mass: [-0.0502353264, -0.000641208793, -0.00066369505],
            inertia_per_kg: [0.000111720097, 0.00137159566, 0.00137177255, -7.72934791e-06, -5.15267329e-06, -1.64012213e-07]}
    poses:
      - {name: rest1, rpy_deg: [165.130008, 1.45337719, 0.582696479], can_topple: true, probability: 0.115, drops: 23}
      - {name: rest2, rpy_deg: [-12.3307872, 2.43061173, -0.582838715], can_topple: true, probability: 0.105, drops: 21}
      - {name: rest3, rpy_deg: [-80.5772225, 1.57181179, -0.243823194], can_topple: true, probability: 0.085, drops: 17}
      - {name: rest4, rpy_deg: [132.605185, 2.53454292, 0.496478749], can_topple: true, probability: 0.06, drops: 12}
      - {name: rest5, rpy_deg: [-45.2814522, 2.70061165, -0.504198613], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest6, rpy_deg: [29.3995964, 2.6094217, -0.415235711], can_topple: true, probability: 0.05, drops: 10}
      - {name: rest7, rpy_deg: [90.9012061, 3.22149717, 0.165761466], can_topple: true, probability: 0.05, drops: 10}
  - name: fork
    # 16384 visual triangles, 3000 kept
    kind: cutlery
    visual_mesh: household/fork/visual.obj
    collision_mesh: household/fork/collision.obj
    convex_pieces: true
    mass: 0.00980080902
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 1.9601618e-05, center_of_mass: [-0.0339163328, 0.000390993765, 0.000280413109],
            inertia_per_kg: [3.42986215e-05, 0.00239339337, 0.00240870017, -3.54784566e-05, -2.74905957e-05, -1.58660086e-07]}
    poses:
      - {name: rest1, rpy_deg: [-1.4982682, 1.63062469, -0.935941476], can_topple: true, probability: 0.46, drops: 92}
      - {name: rest2, rpy_deg: [-176.868582, 0.0955535317, 0.852646855], can_topple: true, probability: 0.455, drops: 91,
         usable: false, reason: "0 points at the default camera (no_object_in_view): under the segmentation's 500"}
      - {name: rest3, rpy_deg: [-85.9471088, -1.89962389, -1.06287798], can_topple: true, probability: 0.065, drops: 13}
  - name: glue_1
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/glue_1/visual.obj
    collision_mesh: household/glue_1/collision.obj
    convex_pieces: true
    mass: 0.0539676886
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000107935377, center_of_mass: [-6.40630648e-05, 0.000298900312, -0.0179958479],
            inertia_per_kg: [0.000866319935, 0.000718664946, 0.000253693007, 1.73729992e-06, -2.72768966e-07, 1.68528828e-05]}
    poses:
      - {name: rest1, rpy_deg: [168.073327, 88.4877318, 166.385764], can_topple: true, probability: 0.4, drops: 80}
      - {name: rest2, rpy_deg: [-109.924424, -88.8774462, 111.606381], can_topple: true, probability: 0.34, drops: 68}
      - {name: rest3, rpy_deg: [99.0758075, 0.696723715, 89.6284421], can_topple: true, probability: 0.085, drops: 17}
      - {name: rest4, rpy_deg: [-91.9978054, -3.73811662, 90.6701754], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest5, rpy_deg: [6.95466532, 0.240555322, 89.1524173], can_topple: true, probability: 0.05, drops: 10}
  - name: glue_2
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/glue_2/visual.obj
    collision_mesh: household/glue_2/collision.obj
    convex_pieces: true
    mass: 0.0632177597
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000126435519, center_of_mass: [0.0011740407, -0.00138596031, -0.00903071254],
            inertia_per_kg: [0.00163003619, 0.00168225962, 0.000186725028, -1.68970034e-05, 1.7283084e-05, 9.46248616e-05]}
    poses:
      - {name: rest1, rpy_deg: [-94.3499276, -17.593485, 88.5264446], can_topple: true, probability: 0.41, drops: 82}
      - {name: rest2, rpy_deg: [87.8361393, 10.5295096, 92.0461138], can_topple: true, probability: 0.305, drops: 61}
      - {name: rest3, rpy_deg: [-98.6353914, 78.0924476, -95.5314909], can_topple: true, probability: 0.075, drops: 15}
      - {name: rest4, rpy_deg: [86.7165934, -0.39113167, -88.1425085], can_topple: true, probability: 0.06, drops: 12}
      - {name: rest5, rpy_deg: [-96.9611287, 56.6608412, -94.0257541], can_topple: true, probability: 0.06, drops: 12}
  - name: green_bowl
    # 10000 visual triangles, 3000 kept
    kind: bowl
    visual_mesh: household/green_bowl/visual.obj
    collision_mesh: household/green_bowl/collision.obj
    convex_pieces: true
    mass: 0.0209603161
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.19206322e-05, center_of_mass: [-0.000117044461, 0.000561657652, -0.00513011559],
            inertia_per_kg: [0.00139273145, 0.00140865307, 0.00232778251, 1.11694276e-05, 6.91553471e-06, -2.14204765e-06]}
    poses:
      - {name: rest1, rpy_deg: [0.168230093, -0.479930283, 28.4422589], can_topple: false, probability: 0.715, drops: 143}
      - {name: rest2, rpy_deg: [-179.814571, 0.442725586, 151.564226], can_topple: false, probability: 0.28, drops: 56}
  - name: green_cup
    # 20000 visual triangles, 3000 kept
    kind: cup
    visual_mesh: household/green_cup/visual.obj
    collision_mesh: household/green_cup/collision.obj
    convex_pieces: true
    mass: 0.031530132
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.30602639e-05, center_of_mass: [0.00423826152, 2.84597256e-05, -0.000867580455],
            inertia_per_kg: [0.000944935971, 0.00123453648, 0.00134653626, 8.16975977e-07, -5.52365658e-05, 2.51659064e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.000426021038, -5.1286173e-05, 1.21631569], can_topple: true, probability: 0.31, drops: 62}
      - {name: rest2, rpy_deg: [-86.7916131, 31.481139, -17.263675], can_topple: true, probability: 0.3, drops: 60}
      - {name: rest3, rpy_deg: [86.3762126, 30.1257358, 17.9472289], can_topple: true, probability: 0.185, drops: 37}
      - {name: rest4, rpy_deg: [-179.998491, -0.0292667578, 178.783534], can_topple: true, probability: 0.18, drops: 36}
  - name: grey_plate
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/grey_plate/visual.obj
    collision_mesh: household/grey_plate/collision.obj
    convex_pieces: true
    mass: 0.0380965705
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 7.61931411e-05, center_of_mass: [0.0036657527, 0.0090753025, -0.00584431098],
            inertia_per_kg: [0.00233216174, 0.00242616954, 0.00468482441, 2.75162851e-05, 7.0356191e-06, -1.83799804e-05]}
    poses:
      - {name: rest1, rpy_deg: [0.371955514, -0.560518386, 60.6439017], can_topple: false, probability: 0.56, drops: 112}
      - {name: rest2, rpy_deg: [179.582592, 0.269730835, 119.27387], can_topple: false, probability: 0.44, drops: 88}
  - name: knife
    # 16384 visual triangles, 2998 kept
    kind: cutlery
    visual_mesh: household/knife/visual.obj
    collision_mesh: household/knife/collision.obj
    convex_pieces: true
    mass: 0.0109177554
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.18355107e-05, center_of_mass: [-0.0278935726, 0.00168889862, 1.45035167e-06],
            inertia_per_kg: [2.80507068e-05, 0.00375108203, 0.00375780582, 2.64105338e-05, 6.73206887e-05, -1.27007723e-06]}
    poses:
      - {name: rest1, rpy_deg: [-24.6757212, -0.255367713, 1.41728049], can_topple: true, probability: 0.435, drops: 87}
      - {name: rest2, rpy_deg: [173.098514, 2.2446389, -1.13058126], can_topple: true, probability: 0.33, drops: 66}
      - {name: rest3, rpy_deg: [-74.1517009, 0.423153547, 1.45585048], can_topple: true, probability: 0.1, drops: 20}
      - {name: rest4, rpy_deg: [-161.266782, 1.91996888, -0.544264481], can_topple: true, probability: 0.055, drops: 11,
         usable: false, reason: "0 points at the default camera (no_object_in_view): under the segmentation's 500"}
  - name: large_clamp
    # 16384 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/large_clamp/visual.obj
    collision_mesh: household/large_clamp/collision.obj
    convex_pieces: true
    mass: 0.0665659417
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.000133131883, center_of_mass: [0.00611423282, 0.00031629838, -9.37199078e-05],
            inertia_per_kg: [0.000887579689, 0.00168127058, 0.00243257083, -2.27550672e-05, 1.39816108e-05, 1.23407989e-06]}
    poses:
      - {name: rest1, rpy_deg: [178.195259, 1.67938111, 2.94312433], can_topple: false, probability: 0.5, drops: 100}
      - {name: rest2, rpy_deg: [-0.783437784, 2.67235494, -2.82470297], can_topple: false, probability: 0.475, drops: 95}
  - name: large_marker
    # 16384 visual triangles, 2998 kept
    kind: tool
    visual_mesh: household/large_marker/visual.obj
    collision_mesh: household/large_marker/collision.obj
    convex_pieces: true
    mass: 0.0136999718
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.73999436e-05, center_of_mass: [-0.00279743514, 7.64266341e-05, -0.000156180103],
            inertia_per_kg: [3.8841388e-05, 0.00113071929, 0.00113080229, -6.59877701e-06, -5.70184713e-07, 7.02290407e-08]}
    poses:
      - {name: rest1, rpy_deg: [-95.9521933, -0.25363029, -0.148139281], can_topple: true, probability: 0.15, drops: 30}
      - {name: rest2, rpy_deg: [152.402148, 0.199884575, 0.484285329], can_topple: true, probability: 0.125, drops: 25}
      - {name: rest3, rpy_deg: [51.1223164, 0.642646119, -0.126846683], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest4, rpy_deg: [-67.672103, -0.375271463, -0.349528691], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest5, rpy_deg: [0.0943191503, 0.000830086361, -0.44396031], can_topple: true, probability: 0.075, drops: 15}
      - {name: rest6, rpy_deg: [-33.1986806, -0.268413557, -0.478793182], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest7, rpy_deg: [-160.292692, -0.125575077, 0.352370305], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest8, rpy_deg: [179.002427, -0.134429659, 0.447670964], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest9, rpy_deg: [26.6235912, 0.22748926, -0.309646254], can_topple: true, probability: 0.055, drops: 11}
  - name: medium_clamp
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/medium_clamp/visual.obj
    collision_mesh: household/medium_clamp/collision.obj
    convex_pieces: true
    mass: 0.0274897934
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.49795869e-05, center_of_mass: [0.0074871408, 4.47426547e-05, 0.000580278598],
            inertia_per_kg: [0.00036564781, 0.000645246005, 0.000945146748, 7.99770551e-06, 7.87697658e-06, -2.20609593e-06]}
    poses:
      - {name: rest1, rpy_deg: [-177.659664, 3.44608765, 179.947026], can_topple: false, probability: 0.445, drops: 89}
      - {name: rest2, rpy_deg: [10.9944698, 3.33688481, -1.38130461], can_topple: false, probability: 0.245, drops: 49}
      - {name: rest3, rpy_deg: [0.00137298311, 3.98457925, -0.0336571575], can_topple: false, probability: 0.165, drops: 33}
      - {name: rest4, rpy_deg: [-90.0013177, 14.2203763, 1.00260717], can_topple: true, probability: 0.085, drops: 17}
  - name: mini_claw_hammer_1
    # dropped a pose of 20 drops tilts 2.70335513 deg within 1 s when placed
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/mini_claw_hammer_1/visual.obj
    collision_mesh: household/mini_claw_hammer_1/collision.obj
    convex_pieces: true
    mass: 0.0603632226
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000120726445, center_of_mass: [-0.00703781214, 0.00515103939, -0.000249903709],
            inertia_per_kg: [0.000314164266, 0.00236971114, 0.00260601268, 8.75086429e-05, -2.94426367e-05, 5.74200111e-06]}
    poses:
      - {name: rest1, rpy_deg: [-179.393311, -1.40685796, -178.314503], can_topple: false, probability: 0.475, drops: 95}
      - {name: rest2, rpy_deg: [0.823721147, 0.223176207, -1.68200567], can_topple: false, probability: 0.4, drops: 80}
  - name: orange_cup
    # 20000 visual triangles, 3000 kept
    kind: cup
    visual_mesh: household/orange_cup/visual.obj
    collision_mesh: household/orange_cup/collision.obj
    convex_pieces: true
    mass: 0.031530132
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.30602639e-05, center_of_mass: [0.00423826152, 2.84597256e-05, -0.000867580455],
            inertia_per_kg: [0.000944935971, 0.00123453648, 0.00134653626, 8.16975977e-07, -5.52365658e-05, 2.51659064e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.000426021038, -5.1286173e-05, 1.21631569], can_topple: true, probability: 0.31, drops: 62}
      - {name: rest2, rpy_deg: [-86.7916131, 31.481139, -17.263675], can_topple: true, probability: 0.3, drops: 60}
      - {name: rest3, rpy_deg: [86.3762126, 30.1257358, 17.9472289], can_topple: true, probability: 0.185, drops: 37}
      - {name: rest4, rpy_deg: [-179.998491, -0.0292667578, 178.783534], can_topple: true, probability: 0.18, drops: 36}
  - name: pen_container_1
    # 16248 visual triangles, 3000 kept
    kind: other
    visual_mesh: household/pen_container_1/visual.obj
    collision_mesh: household/pen_container_1/collision.obj
    convex_pieces: true
    mass: 0.0513525728
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.000102705146, center_of_mass: [-0.00481714798, -0.00190134777, -0.000945677004],
            inertia_per_kg: [0.00189548156, 0.00406709089, 0.00442104489, 0.000118523159, 0.000482985164, -7.13937561e-06]}
    poses:
      - {name: rest1, rpy_deg: [-179.805828, 20.2346401, 178.369856], can_topple: true, probability: 0.31, drops: 62}
      - {name: rest2, rpy_deg: [-89.5109406, -0.262387899, 10.0569498], can_topple: true, probability: 0.235, drops: 47}
      - {name: rest3, rpy_deg: [-0.00131658892, -0.216646911, 1.55290163], can_topple: true, probability: 0.215, drops: 43}
      - {name: rest4, rpy_deg: [89.4062225, 0.206332858, -10.0321901], can_topple: true, probability: 0.17, drops: 34}
      - {name: rest5, rpy_deg: [26.6007123, -89.5235492, 59.336081], can_topple: true, probability: 0.065, drops: 13}
  - name: phillips_screwdriver
    # dropped a pose of 13 drops tilts 3.73811833 deg within 1 s when placed
    # dropped a pose of 12 drops tilts 2.65278373 deg within 1 s when placed
    # 16384 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/phillips_screwdriver/visual.obj
    collision_mesh: household/phillips_screwdriver/collision.obj
    convex_pieces: true
    mass: 0.0385027374
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 7.70054749e-05, center_of_mass: [-0.0489128214, 0.00102942375, -0.000472435043],
            inertia_per_kg: [0.000110929031, 0.0014109025, 0.00141112213, 2.60973676e-06, 7.7168293e-06, 2.58080404e-07]}
    poses:
      - {name: rest1, rpy_deg: [-97.5416788, 2.65311814, -0.00546762566], can_topple: true, probability: 0.1, drops: 20}
      - {name: rest2, rpy_deg: [3.74297816, 2.19368885, 0.235008849], can_topple: true, probability: 0.085, drops: 17}
      - {name: rest3, rpy_deg: [171.271318, 3.09512175, -0.236107167], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest4, rpy_deg: [-18.838498, 1.83948021, 0.233650894], can_topple: true, probability: 0.07, drops: 14}
      - {name: rest5, rpy_deg: [-62.9294902, 2.45072273, 0.132081594], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest6, rpy_deg: [26.7006062, 2.18985267, 0.1987067], can_topple: true, probability: 0.05, drops: 10}
  - name: plastic_apple
    # dropped a pose of 22 drops tilts 3.4718831 deg within 1 s when placed
    # dropped a pose of 18 drops tilts 2.76684182 deg within 1 s when placed
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_apple/visual.obj
    collision_mesh: household/plastic_apple/collision.obj
    convex_pieces: true
    mass: 0.123297695
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000246595391, center_of_mass: [0.00131058019, -0.00386124266, 0.0363367327],
            inertia_per_kg: [0.000611231884, 0.000621193291, 0.000618467134, 1.00067964e-06, 1.70307514e-06, -2.10689769e-06]}
    poses:
      - {name: rest1, rpy_deg: [178.92318, -5.03171949, -121.625165], can_topple: true, probability: 0.145, drops: 29}
      - {name: rest2, rpy_deg: [-0.000750424359, -0.000447651364, -54.9780781], can_topple: true, probability: 0.09, drops: 18}
  - name: plastic_banana
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_banana/visual.obj
    collision_mesh: household/plastic_banana/collision.obj
    convex_pieces: true
    mass: 0.0857662467
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000171532493, center_of_mass: [-0.00325871558, -0.0240455479, -0.000836107],
            inertia_per_kg: [0.000240256331, 0.00239586165, 0.00248664086, -7.55541731e-05, 6.76097465e-06, 1.89963314e-05]}
    poses:
      - {name: rest1, rpy_deg: [-163.326942, 0.411682603, -9.4833407], can_topple: false, probability: 0.515, drops: 103}
      - {name: rest2, rpy_deg: [0.00553751988, -0.00131024629, 9.04219262], can_topple: false, probability: 0.48, drops: 96}
  - name: plastic_lemon
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_lemon/visual.obj
    collision_mesh: household/plastic_lemon/collision.obj
    convex_pieces: true
    mass: 0.0484172593
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 9.68345186e-05, center_of_mass: [-0.010770493, 0.0210142182, 0.0262085336],
            inertia_per_kg: [0.000314370334, 0.00032501249, 0.000351002699, -3.15521321e-05, 1.12679847e-06, -1.18300394e-07]}
    poses:
      - {name: rest1, rpy_deg: [89.8728345, 41.4300774, -7.63246178], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest2, rpy_deg: [-92.9750492, -53.9350481, 11.2606079], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest3, rpy_deg: [-174.204733, 3.55657131, -133.582521], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest4, rpy_deg: [19.2255084, 8.75278705, -46.1460484], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest5, rpy_deg: [131.886727, 18.741752, 29.5776887], can_topple: true, probability: 0.05, drops: 10}
      - {name: rest6, rpy_deg: [0.695610932, -10.4492168, -45.7806333], can_topple: true, probability: 0.05, drops: 10}
  - name: plastic_orange
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_orange/visual.obj
    collision_mesh: household/plastic_orange/collision.obj
    convex_pieces: true
    mass: 0.101361326
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000202722652, center_of_mass: [-0.00714226908, -0.0183682628, 0.0336336436],
            inertia_per_kg: [0.000539133076, 0.000526236806, 0.000531110591, -1.85870551e-06, 3.82534933e-06, -1.58959092e-06]}
    poses:
      - {name: rest1, rpy_deg: [159.737971, -19.2287885, -133.334272], can_topple: true, probability: 0.145, drops: 29}
      - {name: rest2, rpy_deg: [143.315124, 6.47567389, 41.8337725], can_topple: true, probability: 0.1, drops: 20}
      - {name: rest3, rpy_deg: [130.127122, -23.8369696, 18.4782724], can_topple: true, probability: 0.09, drops: 18}
      - {name: rest4, rpy_deg: [128.567624, -0.646632415, 31.7683011], can_topple: true, probability: 0.085, drops: 17}
      - {name: rest5, rpy_deg: [2.99385184, 4.9743433, -71.8795868], can_topple: true, probability: 0.07, drops: 14}
      - {name: rest6, rpy_deg: [159.170768, -8.89146938, -130.330117], can_topple: true, probability: 0.06, drops: 12}
  - name: plastic_peach
    # dropped a pose of 22 drops tilts 4.68099733 deg within 1 s when placed
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_peach/visual.obj
    collision_mesh: household/plastic_peach/collision.obj
    convex_pieces: true
    mass: 0.0586069024
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000117213805, center_of_mass: [-0.0150473257, 0.00678399716, 0.0282596031],
            inertia_per_kg: [0.000372702353, 0.000361998636, 0.000385471962, -1.68096483e-05, 4.0343813e-06, -4.86107249e-06]}
    poses:
      - {name: rest1, rpy_deg: [144.605134, 37.3026966, 35.5707859], can_topple: true, probability: 0.135, drops: 27}
      - {name: rest2, rpy_deg: [-52.7415402, -15.6842426, -21.5556144], can_topple: true, probability: 0.055, drops: 11}
  - name: plastic_pear
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_pear/visual.obj
    collision_mesh: household/plastic_pear/collision.obj
    convex_pieces: true
    mass: 0.09810262
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.00019620524, center_of_mass: [-0.0324371662, 0.0120655325, 0.0297303755],
            inertia_per_kg: [0.000692813536, 0.00043086776, 0.000660867353, -1.87018404e-05, 1.31640396e-06, 9.08920759e-05]}
    poses:
      - {name: rest1, rpy_deg: [0.227784024, -2.05937143, -85.4097665], can_topple: true, probability: 0.16, drops: 32}
      - {name: rest2, rpy_deg: [-141.870319, 1.00326379, 86.6877175], can_topple: true, probability: 0.145, drops: 29}
      - {name: rest3, rpy_deg: [-130.202572, -40.6812461, 68.1777649], can_topple: true, probability: 0.105, drops: 21}
      - {name: rest4, rpy_deg: [-130.473193, 58.5972715, -67.5129246], can_topple: true, probability: 0.09, drops: 18}
      - {name: rest5, rpy_deg: [-23.3113505, 67.7212609, 48.1012376], can_topple: true, probability: 0.07, drops: 14}
      - {name: rest6, rpy_deg: [-70.2983473, 75.8357488, -2.19494268], can_topple: true, probability: 0.07, drops: 14}
      - {name: rest7, rpy_deg: [-42.5471072, -62.4161592, -27.6521872], can_topple: true, probability: 0.06, drops: 12}
  - name: plastic_plum
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_plum/visual.obj
    collision_mesh: household/plastic_plum/collision.obj
    convex_pieces: true
    mass: 0.0430888192
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 8.61776383e-05, center_of_mass: [-0.0077426113, 0.0194922316, 0.0237203375],
            inertia_per_kg: [0.000291606309, 0.000308467401, 0.000310303749, -3.34058745e-06, -2.43766503e-06, 5.22615586e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.00330055125, 0.000525218378, -24.4617485], can_topple: true, probability: 0.185, drops: 37}
  - name: plastic_strawberry
    # 16384 visual triangles, 3000 kept
    kind: fruit
    visual_mesh: household/plastic_strawberry/visual.obj
    collision_mesh: household/plastic_strawberry/collision.obj
    convex_pieces: true
    mass: 0.0241617241
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.83234483e-05, center_of_mass: [-0.00149387279, 0.0154326799, 0.0211145033],
            inertia_per_kg: [0.000207276283, 0.000211510399, 0.000208979051, -2.02353462e-05, -5.38618347e-07, -6.18879352e-06]}
    poses:
      - {name: rest1, rpy_deg: [99.9574755, 13.4550215, 25.9948617], can_topple: true, probability: 0.15, drops: 30}
      - {name: rest2, rpy_deg: [-81.3001254, -45.2669488, -14.207929], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest3, rpy_deg: [-134.195719, -61.1251234, -163.278576], can_topple: true, probability: 0.075, drops: 15}
      - {name: rest4, rpy_deg: [0.135512145, 3.4798228, -45.3909059], can_topple: true, probability: 0.06, drops: 12}
  - name: plate
    # 16384 visual triangles, 2994 kept
    kind: plate
    visual_mesh: household/plate/visual.obj
    collision_mesh: household/plate/collision.obj
    convex_pieces: true
    mass: 0.0289159311
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.78318622e-05, center_of_mass: [-0.0100059721, 0.00124693958, 0.00884969262],
            inertia_per_kg: [0.00457001242, 0.0045910839, 0.0089831579, -1.45372361e-05, -2.30333129e-05, -3.43840408e-05]}
    poses:
      - {name: rest1, rpy_deg: [0.000256845714, 0.00074339901, -32.5400817], can_topple: false, probability: 0.52, drops: 104}
      - {name: rest2, rpy_deg: [179.983142, -0.397016406, -147.62636], can_topple: false, probability: 0.475, drops: 95}
  - name: plate_holder
    # 3644 visual triangles, 3000 kept
    kind: other
    visual_mesh: household/plate_holder/visual.obj
    collision_mesh: household/plate_holder/collision.obj
    convex_pieces: true
    mass: 0.108909084
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000217818168, center_of_mass: [-0.022500061, 0.0212663745, 0.0100001037],
            inertia_per_kg: [0.00315014817, 0.00903711048, 0.00695066994, 1.46675022e-09, 0, -4.81475926e-09]}
    poses:
      - {name: rest1, rpy_deg: [89.9972943, 0.000242483737, 0.828403605], can_topple: true, probability: 0.505, drops: 101}
      - {name: rest2, rpy_deg: [-90.0000039, 0.000116896105, -0.828438899], can_topple: true, probability: 0.23, drops: 46}
      - {name: rest3, rpy_deg: [-177.290023, -0.000233878387, 0.584362619], can_topple: true, probability: 0.1, drops: 20}
      - {name: rest4, rpy_deg: [-2.63415974, -0.000193851329, -0.645732746], can_topple: true, probability: 0.095, drops: 19}
  - name: poker_1
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/poker_1/visual.obj
    collision_mesh: household/poker_1/collision.obj
    convex_pieces: true
    mass: 0.0526662314
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000105332463, center_of_mass: [-0.000350636154, -0.000314584861, -6.04702749e-05],
            inertia_per_kg: [0.000318931624, 0.000691105806, 0.000944112815, -3.27007928e-06, 1.61142476e-06, 2.15068581e-06]}
    poses:
      - {name: rest1, rpy_deg: [179.999614, -0.000862885644, -167.158287], can_topple: false, probability: 0.435, drops: 87}
      - {name: rest2, rpy_deg: [0.00205110318, -0.00146666349, -12.8418272], can_topple: false, probability: 0.375, drops: 75}
      - {name: rest3, rpy_deg: [-89.694184, -0.875387153, 1.2921188], can_topple: true, probability: 0.095, drops: 19}
  - name: potato_chip_1
    # 10000 visual triangles, 3000 kept
    kind: box
    visual_mesh: household/potato_chip_1/visual.obj
    collision_mesh: household/potato_chip_1/collision.obj
    convex_pieces: true
    mass: 0.359766915
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000719533831, center_of_mass: [-8.29931752e-05, 0.000238029778, 0.00143047547],
            inertia_per_kg: [0.00378200045, 0.003775218, 0.000561769754, -1.23242335e-06, -3.34605052e-06, 9.44470121e-06]}
    poses:
      - {name: rest1, rpy_deg: [89.4226399, -0.000936493509, -88.6708588], can_topple: true, probability: 0.1, drops: 20}
      - {name: rest2, rpy_deg: [-89.746311, 23.6471983, -90.5974274], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest3, rpy_deg: [87.3278955, 89.997339, 88.6230788], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest4, rpy_deg: [87.4168236, -59.8037548, -88.2183613], can_topple: true, probability: 0.09, drops: 18}
      - {name: rest5, rpy_deg: [90.4491321, -89.9973011, -91.7441906], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest6, rpy_deg: [-89.7533226, -19.7383929, 88.2286451], can_topple: true, probability: 0.06, drops: 12}
      - {name: rest7, rpy_deg: [-89.999814, 0.00201315011, 88.6713828], can_topple: true, probability: 0.06, drops: 12}
      - {name: rest8, rpy_deg: [-90.0009271, 44.9892035, -90.0275854], can_topple: true, probability: 0.055, drops: 11}
  - name: potato_chip_2
    # dropped a pose of 10 drops tilts 3.40912474 deg within 1 s when placed
    # 10000 visual triangles, 3000 kept
    kind: box
    visual_mesh: household/potato_chip_2/visual.obj
    collision_mesh: household/potato_chip_2/collision.obj
    convex_pieces: true
    mass: 0.366140811
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000732281622, center_of_mass: [0.000114382596, 0.000777126294, 0.00121385405],
            inertia_per_kg: [0.00386541773, 0.0038633761, 0.00056479033, 1.341393e-06, 4.51388723e-06, 6.1772615e-05]}
    poses:
      - {name: rest1, rpy_deg: [-91.1378591, -0.00939814967, 88.0109514], can_topple: true, probability: 0.135, drops: 27}
      - {name: rest2, rpy_deg: [20.458835, 89.9994507, 25.058032], can_topple: true, probability: 0.085, drops: 17}
      - {name: rest3, rpy_deg: [-11.1316828, -89.4168077, 6.53324907], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest4, rpy_deg: [87.7539166, 77.5220937, 92.7183909], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest5, rpy_deg: [88.1683673, -0.000626144162, -88.0161082], can_topple: true, probability: 0.075, drops: 15}
      - {name: rest6, rpy_deg: [-90.7799146, 31.5290794, -89.6878518], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest7, rpy_deg: [-91.1462495, 44.987159, -88.9496892], can_topple: true, probability: 0.055, drops: 11}
  - name: power_drill
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/power_drill/visual.obj
    collision_mesh: household/power_drill/collision.obj
    convex_pieces: true
    mass: 0.265156226
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000530312452, center_of_mass: [-0.0156898673, -0.000206133977, 0.0119667028],
            inertia_per_kg: [0.0040586844, 0.00514167165, 0.00132443304, 7.72711016e-06, -0.000342633111, -1.12419501e-05]}
    poses:
      - {name: rest1, rpy_deg: [-89.2747491, -0.0882966629, -77.4640903], can_topple: false, probability: 0.51, drops: 102}
      - {name: rest2, rpy_deg: [89.9915592, 0.000442058652, 77.4566697], can_topple: false, probability: 0.41, drops: 82}
  - name: red_marker
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/red_marker/visual.obj
    collision_mesh: household/red_marker/collision.obj
    convex_pieces: true
    mass: 0.0136412725
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.7282545e-05, center_of_mass: [-0.0020461213, 5.73356423e-06, 0.000435436329],
            inertia_per_kg: [3.07428134e-05, 0.00164736295, 0.00164729566, -1.04854686e-07, -1.78495759e-05, -5.49315456e-09]}
    poses:
      - {name: rest1, rpy_deg: [-83.7894449, -0.147250576, -0.903139603], can_topple: true, probability: 0.185, drops: 37}
      - {name: rest2, rpy_deg: [157.380681, -0.151175475, 0.317396658], can_topple: true, probability: 0.125, drops: 25}
      - {name: rest3, rpy_deg: [23.5658462, 0.974134106, 0.398078447], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest4, rpy_deg: [117.460547, -0.000682555757, 0.792817344], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest5, rpy_deg: [179.812409, -0.431531369, 179.966763], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest6, rpy_deg: [1.44181088, 0.961038172, 0.0592275176], can_topple: true, probability: 0.06, drops: 12}
      - {name: rest7, rpy_deg: [-16.594965, 1.05123536, -0.225833529], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest8, rpy_deg: [-138.856351, -0.226386786, -0.627561034], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest9, rpy_deg: [-47.8094901, 0.854160928, -0.651732597], can_topple: true, probability: 0.055, drops: 11}
      - {name: rest10, rpy_deg: [46.5954534, 0.689455542, 0.687852233], can_topple: true, probability: 0.05, drops: 10}
  - name: remote_controller_2
    # 20000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/remote_controller_2/visual.obj
    collision_mesh: household/remote_controller_2/collision.obj
    convex_pieces: true
    mass: 0.0758019805
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000151603961, center_of_mass: [-0.00417853238, -4.92235168e-05, 0.00141398295],
            inertia_per_kg: [0.000194027975, 0.00307338498, 0.00321171577, -2.72259704e-05, -7.06300408e-05, -1.93438016e-06]}
    poses:
      - {name: rest1, rpy_deg: [0.281593977, 2.94892661, -0.680568122], can_topple: true, probability: 0.495, drops: 99}
      - {name: rest2, rpy_deg: [-179.999465, 0.00207772384, -179.314104], can_topple: true, probability: 0.465, drops: 93}
  - name: repellent
    # 10000 visual triangles, 3000 kept
    kind: bottle
    visual_mesh: household/repellent/visual.obj
    collision_mesh: household/repellent/collision.obj
    convex_pieces: true
    mass: 0.117258057
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000234516114, center_of_mass: [-0.000885443387, -0.000576524947, -0.0209230537],
            inertia_per_kg: [0.00300480807, 0.00303758419, 0.0002050547, -1.49974589e-06, 3.36611786e-05, 1.64303069e-05]}
    poses:
      - {name: rest1, rpy_deg: [-91.8284354, -0.0795006184, 89.461968], can_topple: true, probability: 0.44, drops: 88}
      - {name: rest2, rpy_deg: [91.1909968, -2.89399297, -89.521612], can_topple: true, probability: 0.415, drops: 83}
  - name: round_plate_1
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/round_plate_1/visual.obj
    collision_mesh: household/round_plate_1/collision.obj
    convex_pieces: true
    mass: 0.0312449288
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.24898577e-05, center_of_mass: [-0.00153012331, -0.000892358871, -0.00203865948],
            inertia_per_kg: [0.00173787758, 0.00171916143, 0.00340788944, 4.18883784e-06, 4.79210428e-05, 2.58742572e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.106374308, -1.46449708, -47.0796681], can_topple: false, probability: 0.55, drops: 110}
      - {name: rest2, rpy_deg: [-179.927679, 1.78233635, -132.929469], can_topple: false, probability: 0.45, drops: 90}
  - name: round_plate_2
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/round_plate_2/visual.obj
    collision_mesh: household/round_plate_2/collision.obj
    convex_pieces: true
    mass: 0.0327263273
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.54526545e-05, center_of_mass: [-0.000566132771, -0.00107928711, -0.00169329566],
            inertia_per_kg: [0.00172543008, 0.00171486353, 0.00339179687, -6.35724676e-06, -1.1194023e-05, 4.16764341e-05]}
    poses:
      - {name: rest1, rpy_deg: [1.28573444, 0.461182407, -19.3472809], can_topple: false, probability: 0.54, drops: 108}
      - {name: rest2, rpy_deg: [-179.013559, -0.3935465, 19.3506209], can_topple: false, probability: 0.455, drops: 91}
  - name: round_plate_3
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/round_plate_3/visual.obj
    collision_mesh: household/round_plate_3/collision.obj
    convex_pieces: true
    mass: 0.0316560235
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.33120469e-05, center_of_mass: [0.00191326129, -0.000619516816, -0.00160513432],
            inertia_per_kg: [0.00171497087, 0.00172841234, 0.00339561259, 1.27830511e-06, 1.69541902e-05, -2.27791913e-05]}
    poses:
      - {name: rest1, rpy_deg: [-0.621158289, -0.799815737, 51.6704899], can_topple: false, probability: 0.545, drops: 109}
      - {name: rest2, rpy_deg: [179.437095, 0.251272882, 128.300483], can_topple: false, probability: 0.455, drops: 91}
  - name: round_plate_4
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/round_plate_4/visual.obj
    collision_mesh: household/round_plate_4/collision.obj
    convex_pieces: true
    mass: 0.0310975248
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.21950496e-05, center_of_mass: [-0.000208001692, -0.000820173758, -0.0016290021],
            inertia_per_kg: [0.00172342606, 0.0017358079, 0.00341345785, -7.1215891e-06, 2.62347955e-06, 1.38048937e-05]}
    poses:
      - {name: rest1, rpy_deg: [0.000500969024, 0.00026302045, 71.6970695], can_topple: false, probability: 0.545, drops: 109}
      - {name: rest2, rpy_deg: [-179.549807, 0.0725596774, -71.5551351], can_topple: false, probability: 0.455, drops: 91}
  - name: scissors
    # 16384 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/scissors/visual.obj
    collision_mesh: household/scissors/collision.obj
    convex_pieces: true
    mass: 0.0234006837
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.68013673e-05, center_of_mass: [0.0145915217, 0.00316213646, 0.00740067438],
            inertia_per_kg: [0.00140983833, 0.000469533962, 0.00185763067, -0.000335956409, -5.79051208e-06, -6.31411497e-06]}
    poses:
      - {name: rest1, rpy_deg: [3.54535836e-05, 0.000888820422, -73.2402854], can_topple: false, probability: 0.475, drops: 95}
      - {name: rest2, rpy_deg: [-179.819803, -1.24121364, -106.764712], can_topple: false, probability: 0.475, drops: 95}
  - name: shampoo
    # 20000 visual triangles, 3000 kept
    kind: bottle
    visual_mesh: household/shampoo/visual.obj
    collision_mesh: household/shampoo/collision.obj
    convex_pieces: true
    mass: 0.136771784
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000273543567, center_of_mass: [7.14056125e-05, 0.000537999959, -0.00199452275],
            inertia_per_kg: [0.00232404616, 0.000303412782, 0.0022063225, -6.97375167e-05, 3.00764024e-05, 8.72727344e-05]}
    poses:
      - {name: rest1, rpy_deg: [-8.25816753, -79.2016373, -78.0059252], can_topple: true, probability: 0.425, drops: 85}
      - {name: rest2, rpy_deg: [170.875829, 78.3848378, -102.834158], can_topple: true, probability: 0.415, drops: 83}
  - name: small_clamp
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/small_clamp/visual.obj
    collision_mesh: household/small_clamp/collision.obj
    convex_pieces: true
    mass: 0.00866496389
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 1.73299278e-05, center_of_mass: [0.00375159459, -0.00016915094, 0.000238705652],
            inertia_per_kg: [0.000223190095, 0.000394764006, 0.000594722002, -1.08576107e-05, -6.9575377e-08, 6.58544783e-08]}
    poses:
      - {name: rest1, rpy_deg: [175.196916, 3.44970856, -14.8664992], can_topple: false, probability: 0.485, drops: 97}
      - {name: rest2, rpy_deg: [0.467365094, 4.5621384, 15.288096], can_topple: false, probability: 0.45, drops: 90}
  - name: small_marker
    # 10000 visual triangles, 3000 kept
    # no usable pose: scenarios cannot use it
    kind: tool
    visual_mesh: household/small_marker/visual.obj
    collision_mesh: household/small_marker/collision.obj
    convex_pieces: true
    mass: 0.00593662628
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 1.18732526e-05, center_of_mass: [-0.00299820117, -4.10252849e-05, -0.000101033368],
            inertia_per_kg: [1.42402239e-05, 0.00141125784, 0.00141118914, -7.36660097e-07, 9.42405989e-06, 5.1983168e-09]}
    poses:
      - {name: rest1, rpy_deg: [-93.4201733, 0.83017957, 0.269485323], can_topple: true, probability: 0.25, drops: 50,
         usable: false, reason: "1.29878586 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest2, rpy_deg: [-177.199337, 1.18517854, 0.136657517], can_topple: true, probability: 0.155, drops: 31,
         usable: false, reason: "1.29259932 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest3, rpy_deg: [19.4045351, 0.378199667, -0.204371138], can_topple: true, probability: 0.09, drops: 18,
         usable: false, reason: "1.31358227 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest4, rpy_deg: [-33.9542564, 0.466307575, 0.0435015345], can_topple: true, probability: 0.08, drops: 16,
         usable: false, reason: "1.32560657 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest5, rpy_deg: [129.167614, 0.887020696, -0.124929946], can_topple: true, probability: 0.065, drops: 13,
         usable: false, reason: "1.33038496 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest6, rpy_deg: [154.883479, 0.890858046, 0.00100766445], can_topple: true, probability: 0.06, drops: 12,
         usable: false, reason: "1.31474115 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest7, rpy_deg: [0.207411485, 0.398864839, -0.12524482], can_topple: true, probability: 0.06, drops: 12,
         usable: false, reason: "1.26831514 cm tall: under the segmentation's 1.5 cm minimum above the table"}
      - {name: rest8, rpy_deg: [42.6790174, 0.348369122, -0.269135376], can_topple: true, probability: 0.055, drops: 11,
         usable: false, reason: "1.31413132 cm tall: under the segmentation's 1.5 cm minimum above the table"}
  - name: soap_dish
    # 10000 visual triangles, 2998 kept
    kind: bowl
    visual_mesh: household/soap_dish/visual.obj
    collision_mesh: household/soap_dish/collision.obj
    convex_pieces: true
    mass: 0.0212834907
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.25669814e-05, center_of_mass: [-0.000112367411, 0.0005327515, 0.00133052253],
            inertia_per_kg: [0.00174308151, 0.00175886033, 0.00312622863, -1.41519415e-05, -3.07800012e-06, -2.09163546e-05]}
    poses:
      - {name: rest1, rpy_deg: [0.000712609602, 0.00116952447, 79.1323688], can_topple: false, probability: 0.555, drops: 111}
      - {name: rest2, rpy_deg: [-179.826537, -0.715539375, 101.029115], can_topple: false, probability: 0.44, drops: 88}
  - name: spoon
    # 16384 visual triangles, 3000 kept
    kind: cutlery
    visual_mesh: household/spoon/visual.obj
    collision_mesh: household/spoon/collision.obj
    convex_pieces: true
    mass: 0.0149642387
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 2.99284773e-05, center_of_mass: [-0.00415298534, -0.00163791949, -0.000714530673],
            inertia_per_kg: [6.4447083e-05, 0.0038029142, 0.00382619025, -2.0533404e-05, -0.00014567671, -1.91040159e-06]}
    poses:
      - {name: rest1, rpy_deg: [-1.81632421, 1.52276862, -0.103502438], can_topple: true, probability: 0.525, drops: 105}
      - {name: rest2, rpy_deg: [-178.911579, -3.58400349, 179.916358], can_topple: true, probability: 0.41, drops: 82}
  - name: square_plate_1
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/square_plate_1/visual.obj
    collision_mesh: household/square_plate_1/collision.obj
    convex_pieces: true
    mass: 0.0281187688
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.62375375e-05, center_of_mass: [-0.000428458434, 0.00140980361, -0.00404833317],
            inertia_per_kg: [0.00199620713, 0.00199298745, 0.00391824746, -1.8029887e-05, 7.45820071e-06, 9.50092036e-06]}
    poses:
      - {name: rest1, rpy_deg: [0.649794422, -0.00135697765, 79.7871873], can_topple: false, probability: 0.55, drops: 110}
      - {name: rest2, rpy_deg: [-179.462167, 0.00334952965, -79.7845035], can_topple: false, probability: 0.445, drops: 89}
  - name: square_plate_2
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/square_plate_2/visual.obj
    collision_mesh: household/square_plate_2/collision.obj
    convex_pieces: true
    mass: 0.0295898472
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.91796944e-05, center_of_mass: [0.00125677822, -0.000414486792, -0.00421065475],
            inertia_per_kg: [0.00199085055, 0.00199226189, 0.00391327766, 8.37575397e-06, 1.14672284e-05, -1.04186281e-05]}
    poses:
      - {name: rest1, rpy_deg: [-0.0675350751, -0.596088183, 42.2368551], can_topple: false, probability: 0.555, drops: 111}
      - {name: rest2, rpy_deg: [179.721895, 0.377502467, 137.761972], can_topple: false, probability: 0.445, drops: 89}
  - name: square_plate_3
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/square_plate_3/visual.obj
    collision_mesh: household/square_plate_3/collision.obj
    convex_pieces: true
    mass: 0.0280718929
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.61437858e-05, center_of_mass: [-0.000214474731, 0.000422484003, -0.00406521923],
            inertia_per_kg: [0.00199128251, 0.00198963776, 0.00391149399, 7.29895806e-06, -5.47545907e-06, 5.1697627e-06]}
    poses:
      - {name: rest1, rpy_deg: [0.00292075832, 0.00197892159, -32.3857425], can_topple: false, probability: 0.555, drops: 111}
      - {name: rest2, rpy_deg: [-179.999771, -0.000362591914, 32.3832807], can_topple: false, probability: 0.445, drops: 89}
  - name: square_plate_4
    # 10000 visual triangles, 3000 kept
    kind: plate
    visual_mesh: household/square_plate_4/visual.obj
    collision_mesh: household/square_plate_4/collision.obj
    convex_pieces: true
    mass: 0.0279114439
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 5.58228878e-05, center_of_mass: [0.00223960396, 0.000912158797, -0.00412471494],
            inertia_per_kg: [0.00200452927, 0.00198841533, 0.00392198922, 1.56453236e-05, -8.34156551e-06, -6.02412491e-08]}
    poses:
      - {name: rest1, rpy_deg: [0.00247166654, 0.00146379273, 87.4484902], can_topple: false, probability: 0.555, drops: 111}
      - {name: rest2, rpy_deg: [-179.914907, -0.395415257, 92.6124808], can_topple: false, probability: 0.445, drops: 89}
  - name: stapler_1
    # 10000 visual triangles, 3000 kept
    kind: tool
    visual_mesh: household/stapler_1/visual.obj
    collision_mesh: household/stapler_1/collision.obj
    convex_pieces: true
    mass: 0.0220540281
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.41080562e-05, center_of_mass: [-0.000531540318, 2.55618473e-05, -0.00295582593],
            inertia_per_kg: [0.000175853616, 0.000398759754, 0.000323047134, -2.18443111e-06, -2.60641528e-05, -7.1321412e-07]}
    poses:
      - {name: rest1, rpy_deg: [-92.0641857, -0.400179897, -9.78175711], can_topple: true, probability: 0.315, drops: 63}
      - {name: rest2, rpy_deg: [90.6804985, 0.916031806, 9.74095686], can_topple: true, probability: 0.22, drops: 44}
      - {name: rest3, rpy_deg: [-0.196117538, -1.21409876, -0.515810059], can_topple: true, probability: 0.19, drops: 38}
      - {name: rest4, rpy_deg: [-179.759818, -13.2380893, 179.837177], can_topple: true, probability: 0.15, drops: 30}
      - {name: rest5, rpy_deg: [-176.976426, 87.8672544, -163.939093], can_topple: true, probability: 0.065, drops: 13}
  - name: stapler_2
    # 20000 visual triangles, 3000 kept
    # no usable pose: scenarios cannot use it
    kind: tool
    visual_mesh: household/stapler_2/visual.obj
    collision_mesh: household/stapler_2/collision.obj
    convex_pieces: true
    mass: 0.0103907651
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 2.07815302e-05, center_of_mass: [-0.00482700168, -0.00014850117, -1.82302946e-05],
            inertia_per_kg: [5.28407489e-05, 0.000422318662, 0.000438507881, 4.52663204e-07, 1.72811287e-06, 8.10959886e-08]}
    poses:
      - {name: rest1, rpy_deg: [-179.994318, -0.000639549406, -1.29877979], can_topple: true, probability: 0.34, drops: 68,
         usable: false, reason: "0 points at the default camera (no_object_in_view): under the segmentation's 500"}
      - {name: rest2, rpy_deg: [-0.445355504, 0.476669951, 1.30615292], can_topple: true, probability: 0.29, drops: 58,
         usable: false, reason: "0 points at the default camera (no_object_in_view): under the segmentation's 500"}
      - {name: rest3, rpy_deg: [-92.9948391, 0.0646511516, 0.718377648], can_topple: true, probability: 0.21, drops: 42,
         usable: false, reason: "0 points at the default camera (no_object_in_view): under the segmentation's 500"}
      - {name: rest4, rpy_deg: [90.0529967, -0.00149424878, -0.785406472], can_topple: true, probability: 0.125, drops: 25,
         usable: false, reason: "0 points at the default camera (no_object_in_view): under the segmentation's 500"}
  - name: sugar_box
    # 16384 visual triangles, 3000 kept
    kind: box
    visual_mesh: household/sugar_box/visual.obj
    collision_mesh: household/sugar_box/collision.obj
    convex_pieces: true
    mass: 0.318966429
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000637932859, center_of_mass: [0.00201052057, -0.000339041548, -0.000299160604],
            inertia_per_kg: [0.000789566739, 0.00264433084, 0.00315749929, -4.42902768e-06, 1.2117675e-06, -4.90520068e-07]}
    poses:
      - {name: rest1, rpy_deg: [-179.655594, -1.38582927, -175.20248], can_topple: false, probability: 0.405, drops: 81}
      - {name: rest2, rpy_deg: [0.0424850198, -1.342244, -4.80205166], can_topple: false, probability: 0.375, drops: 75}
      - {name: rest3, rpy_deg: [-91.1843546, -0.534632044, -0.0578496079], can_topple: true, probability: 0.14, drops: 28}
      - {name: rest4, rpy_deg: [90.0152688, -0.0023395261, 0.145053079], can_topple: true, probability: 0.05, drops: 10}
  - name: suger_1
    # dropped a pose of 20 drops tilts 2.81034745 deg within 1 s when placed
    # 15000 visual triangles, 3000 kept
    kind: box
    visual_mesh: household/suger_1/visual.obj
    collision_mesh: household/suger_1/collision.obj
    convex_pieces: true
    mass: 0.112456768
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: collision_union, volume: 0.000224913536, center_of_mass: [0.000537850424, -0.000831841113, 0.00212477132],
            inertia_per_kg: [0.000727542424, 0.000726639565, 0.000469788195, 9.4694543e-07, 7.23199652e-06, -1.48903957e-05]}
    poses:
      - {name: rest1, rpy_deg: [-176.707317, -3.04408667, 61.4628139], can_topple: true, probability: 0.145, drops: 29}
      - {name: rest2, rpy_deg: [-83.7198628, 16.7568126, -90.75625], can_topple: true, probability: 0.095, drops: 19}
      - {name: rest3, rpy_deg: [2.4241337, 1.43502251, -62.998842], can_topple: true, probability: 0.09, drops: 18}
      - {name: rest4, rpy_deg: [-0.0256938561, 87.8780304, -7.85498987], can_topple: true, probability: 0.075, drops: 15}
      - {name: rest5, rpy_deg: [83.517962, 76.2283579, 76.1735266], can_topple: true, probability: 0.065, drops: 13}
  - name: suger_2
    # dropped a pose of 23 drops tilts 6.05958074 deg within 1 s when placed
    # dropped a pose of 21 drops tilts 4.3160868 deg within 1 s when placed
    # 15000 visual triangles, 3000 kept
    kind: box
    visual_mesh: household/suger_2/visual.obj
    collision_mesh: household/suger_2/collision.obj
    convex_pieces: true
    mass: 0.0834244878
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 0.000166848976, center_of_mass: [0.000545510593, -0.000586630982, 0.00247228816],
            inertia_per_kg: [0.000756544782, 0.000757950599, 0.000327271745, -2.06779483e-07, 1.01800858e-05, -1.1987586e-05]}
    poses:
      - {name: rest1, rpy_deg: [91.222058, 73.9223247, 90.3868059], can_topple: true, probability: 0.08, drops: 16}
      - {name: rest2, rpy_deg: [1.03677583, 1.22809471, -51.0922267], can_topple: true, probability: 0.07, drops: 14}
      - {name: rest3, rpy_deg: [-177.9621, -2.47197337, 51.1768278], can_topple: true, probability: 0.065, drops: 13}
      - {name: rest4, rpy_deg: [89.8351361, 3.37294611, 91.6494363], can_topple: true, probability: 0.06, drops: 12}
  - name: yellow_bowl
    # 10000 visual triangles, 3000 kept
    kind: bowl
    visual_mesh: household/yellow_bowl/visual.obj
    collision_mesh: household/yellow_bowl/collision.obj
    convex_pieces: true
    mass: 0.0201217853
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 4.02435705e-05, center_of_mass: [3.15685015e-07, 0.000169766875, -0.00502171279],
            inertia_per_kg: [0.0013918636, 0.00142532671, 0.00234463263, -4.78104774e-06, 1.69206013e-06, -7.8427053e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.590642926, -0.0717889352, -29.2384763], can_topple: false, probability: 0.705, drops: 141}
      - {name: rest2, rpy_deg: [179.519369, 0.0626666762, 29.2317551], can_topple: false, probability: 0.285, drops: 57}
  - name: yellow_cup
    # 20000 visual triangles, 3000 kept
    kind: cup
    visual_mesh: household/yellow_cup/visual.obj
    collision_mesh: household/yellow_cup/collision.obj
    convex_pieces: true
    mass: 0.031530132
    friction: 0.4
    rolling_friction: 0.001
    spinning_friction: 0.001
    solid: {from: visual_mesh, volume: 6.30602639e-05, center_of_mass: [0.00423826152, 2.84597256e-05, -0.000867580455],
            inertia_per_kg: [0.000944935971, 0.00123453648, 0.00134653626, 8.16975977e-07, -5.52365658e-05, 2.51659064e-06]}
    poses:
      - {name: rest1, rpy_deg: [-0.00131724942, 0.000926560579, 3.0744696], can_topple: true, probability: 0.335, drops: 67}
      - {name: rest2, rpy_deg: [-86.191779, 31.8482619, -6.17483772], can_topple: true, probability: 0.275, drops: 55}
      - {name: rest3, rpy_deg: [86.7702238, 30.5593707, 9.22051506], can_topple: true, probability: 0.18, drops: 36}
      - {name: rest4, rpy_deg: [-179.995185, 0.00189609708, -3.07560312], can_topple: true, probability: 0.175, drops: 35}
