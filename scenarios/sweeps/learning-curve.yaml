# Learning curves on the randomised scenario: F1 against the training
# samples per class (10x10 CV on each subset) for three descriptors.
name: learning-curve
scenario: ../random.yaml
count: 2000
evaluate: {trials: 10, folds: 10, trees: 500, seed: 1, importance: none}
grid:
  descriptors: [agosf-3, agvfh, vfh-contact+action]
  samples_per_class: [10, 25, 50, 100, 200]
