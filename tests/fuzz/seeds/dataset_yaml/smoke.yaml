format: agpush-dataset 1
agpush_version: 0.1.0
git_describe: a676a05-dirty
created: 2026-12-16T15:03:56Z
scenario_file: /work/main/scenarios/smoke.yaml
scenario_hash: 9b9cf3f65ffb8795
seed: 7
count: 4
shard: {index: 0, count: 1}
depth: true
depth_png: {encoder: agpush-libdeflate-1.14/none, level: 1}
source: generated
camera: {width: 640, height: 480, fx: 570.29999999999995, fy: 570.29999999999995, cx: 319.5, cy: 239.5}
scenario:
  name: smoke
  seed: 7
  catalogue: /work/main/assets/objects.yaml
  samples:
    - start:
        x: [-0.03, 0.03]
        y: [0.74, 0.78]
        yaw_deg: [-5, 5]
      push:
        speed: [0.14, 0.16]
        distance_past_contact: [0.1, 0.12]
        approach_distance: 0.03
        direction_jitter_deg: 2
        lateral_jitter: 0.004
        vertical_jitter: 0.004
        tracker_jitter: 0
        tracker_offset: [0, 0, 0]
      randomisation:
        friction: [1, 1]
        mass: [1, 1]
        scale: [1, 1]
      object: marshmallow_box
      pose: upright
      pushes:
        top: 2
        bottom: 1
        left: 1
        right: 1
    - start:
        x: [-0.03, 0.03]
        y: [0.74, 0.78]
        yaw_deg: [-5, 5]
      push:
        speed: [0.14, 0.16]
        distance_past_contact: [0.1, 0.12]
        approach_distance: 0.03
        direction_jitter_deg: 2
        lateral_jitter: 0.004
        vertical_jitter: 0.004
        tracker_jitter: 0
        tracker_offset: [0, 0, 0]
      randomisation:
        friction: [1, 1]
        mass: [1, 1]
        scale: [1, 1]
      object: book
      pose: flat
      pushes:
        left: 1
        right: 1
        centre: 1
    - start:
        x: [-0.03, 0.03]
        y: [0.74, 0.78]
        yaw_deg: [-5, 5]
      push:
        speed: [0.14, 0.16]
        distance_past_contact: [0.1, 0.12]
        approach_distance: 0.03
        direction_jitter_deg: 2
        lateral_jitter: 0.004
        vertical_jitter: 0.004
        tracker_jitter: 0
        tracker_offset: [0, 0, 0]
      randomisation:
        friction: [1, 1]
        mass: [1, 1]
        scale: [1, 1]
      object: ycb_mustard_bottle
      pose: upright
      pushes:
        bottom: 1
  physics:
    time_step: 0.004166666666666667
  labels:
    rest_face_tilt_deg: 20
    rotate_yaw_deg: 15
    min_translation: 0.02
  camera:
    height: 0.6
    look_at_distance: 0.75
    intrinsics:
      width: 640
      height: 480
      fx: 570.3
      fy: 570.3
      cx: 319.5
      cy: 239.5
      near: 0.5
      far: 4
  noise:
    model: kinect-v1
    scale: 1
