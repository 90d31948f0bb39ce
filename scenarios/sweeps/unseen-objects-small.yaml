# A few hundred samples of scenarios/sweeps/unseen-objects.yaml, for CI and a
# first look: the same split and scenarios, small counts, few trees. The
# 5 000-sample cells are left out (the training dataset holds 400).
kind: unseen-objects
name: unseen-objects-small
split: ../household-split.yaml
train: {scenario: ../household-train.yaml, count: 400}
test: {scenario: ../household-test.yaml, count: 120}
evaluate: {trees: 40, trials: 1, seed: 1}
plan_eval: {trials: 10, candidates: 20}
real: ../../tests/data/real/dataset
grid:
  descriptors: [agosf-3, agsf]
  train_objects: [6, all]
  train_samples: [20, 60, 5000]
