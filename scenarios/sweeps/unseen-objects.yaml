# Does scale pay? Learning curves on the household objects never seen in
# training (README "Learning on unseen objects"): one training dataset of
# 130 000 pushes of the split's 55 training objects (about 80 % are valid and describable, so
# it holds the 100 000 of the largest cell), one test dataset of 5 000 pushes
# of its 16 test objects (another seed), and every cell a nested subset of the
# first: F1 and planned success against training samples and objects.
kind: unseen-objects
name: unseen-objects
split: ../household-split.yaml
train: {scenario: ../household-train.yaml, count: 130000}
test: {scenario: ../household-test.yaml, count: 5000}
evaluate: {trees: 500, trials: 3, seed: 1}
plan_eval: {trials: 200, candidates: 200}
real: ../../tests/data/real/dataset   # the human Kinect pushes: sim to real per cell
grid:
  descriptors: [agosf-3, agsf, agvfh, vfh-contact+action]
  train_objects: [6, 15, 30, all]
  train_samples: [300, 1000, 3000, 10000, 30000, 100000]
