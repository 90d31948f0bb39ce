# How the depth noise model and its level change what the descriptors can
# learn, on the paper scenario: every noise model at three noise scales, for
# an octree, a surface-histogram and a baseline descriptor.
name: noise
scenario: ../paper.yaml
evaluate: {trials: 10, folds: 10, trees: 500, seed: 1, importance: none}
grid:
  descriptors: [agosf-3, agvfh, vfh-contact+action]
  noise.model: [none, gaussian, kinect-v1]
  noise.scale: [0.5, 1, 2]
