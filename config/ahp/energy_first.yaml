# The robots and costs of worked_example.yaml under another task nature: energy matters most (3 over
# time, 5 over distance), time over distance 3. Robot B, the most frugal, wins instead of C, the fastest.
task: reach_saving_energy
criteria: [time, energy, distance]
criteria_matrix:
  - [1, 1/3, 3]
  - [3, 1, 5]
  - [1/3, 1/5, 1]
options: [A, B, C]
costs:      # time s, energy, distance m; lower is better
  A: [12, 3, 1]
  B: [6, 2, 4]
  C: [1, 12, 8]
