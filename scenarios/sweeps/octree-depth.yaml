# F1 against octree depth for the three octree descriptor families on the
# paper scenario: AGOSF, its non-grounded twin (with the action features, as
# in Table II) and OMS-EGI, at depths 1..5. Depth 6 would be 8·Σ8^l ≈ 300 k
# dimensions; the shipped sweep stops at 5.
name: octree-depth
scenario: ../paper.yaml
evaluate: {trials: 10, folds: 10, trees: 500, seed: 1, importance: none}
grid:
  descriptors: [agosf-1..5, non-agosf-1..5+action, omsegi-1..5]
