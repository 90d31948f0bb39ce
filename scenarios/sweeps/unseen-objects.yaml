# Does scale pay? Learning curves on the household objects never seen in
# training (README "Learning on unseen objects"): one training dataset of
# 100 000 pushes of the split's 55 training objects, one test dataset of
# 5 000 pushes of its 16 test objects (another seed), and every cell a nested
# subset of the first: F1 against training samples and training objects.
kind: unseen-objects
name: unseen-objects
split: ../household-split.yaml
train: {scenario: ../household-train.yaml, count: 100000}
test: {scenario: ../household-test.yaml, count: 5000}
evaluate: {trees: 500, trials: 3, seed: 1}
grid:
  descriptors: [agosf-3, agsf, agvfh, vfh-contact+action]
  train_objects: [6, 15, 30, all]
  train_samples: [300, 1000, 3000, 10000, 30000, 100000]
