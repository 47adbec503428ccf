# SPEC.md 7.1's worked example: robots A, B and C bid for "reach the goal", a task whose nature puts
# time well ahead of energy and distance. The costs are chosen so the 1/3/5/7/9 table turns them into
# exactly SPEC's option matrices: time 12/6 = 2 -> 3, 12/1 -> 9, 6/1 -> 7 (B^t); energy 3/2 -> 3,
# 12/3 = 4 -> 5, 12/2 = 6 -> 7 (B^e); distance 4/1 -> 5, 8/1 -> 9, 8/4 = 2 -> 3 (B^d = A).
# splkit ahp config/ahp/worked_example.yaml: w = (0.7482, 0.1804, 0.0714), robot C wins.
task: reach
criteria: [time, energy, distance]
criteria_matrix:
  - [1, 5, 9]
  - [1/5, 1, 3]
  - [1/9, 1/3, 1]
options: [A, B, C]
costs:      # time s, energy, distance m; lower is better
  A: [12, 3, 1]
  B: [6, 2, 4]
  C: [1, 12, 8]
ratio_mode: lookup
weights: column-mean
max_cr: 0.1
