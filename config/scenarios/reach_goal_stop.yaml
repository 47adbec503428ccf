name: reach_goal_stop
description: The same three robots; the winner stops at 10 s (its planning thread halts, so no messages and no walking) and the second-best takes over
duration: 60
seed: 7
fidelity: kinematic
threads: threads_allocation.yaml
# Halves of 90 s: the governor spreads the team's 1200 packets over them, so acknowledgements can
# go every second (in a 10-minute half they could not: see the README's allocation section).
game: {state: playing, half_seconds: 90, inactive_seconds: 600, fallen_seconds: 600}   # waiting robots stay on the field
network: {loss: 0.1, delay: 0.01, jitter: 0.02}
teams:
  - number: 5
    robots:
      - {player: 1, at: [-4.0, 2.0, 0.0]}
      - {player: 2, at: [-3.0, 0.0, 0.0]}
      - {player: 3, at: [-1.0, -1.0, 0.0]}
events:
  - {at: 10, robot: 3, pause: planning}
modules:
  TeamComm: {half_seconds: 90, stoppage_seconds: 0}   # this game: halves of 90 s, no READY or SET
  TeamAllocator:
    ack_period: 1.0
    ack_timeout: 5.0
    gamma: 3.5
    stall_seconds: 4.0
    natures:
      # time matters most, then energy, then distance (SPEC.md 7.1's worked example)
      reach: {criteria: [time, energy, distance], matrix: [[1, 5, 9], ["1/5", 1, 3], ["1/9", "1/3", 1]]}
    tasks:
      - {nature: reach, target: [3.5, 0.0], radius: 0.3, auctioneer: 1, at: 1.0}
    robots:
      1: {speed: 0.15, energy_per_metre: 1.0, battery: 1.0}
      2: {speed: 0.22, energy_per_metre: 0.6, battery: 1.0}
      3: {speed: 0.30, energy_per_metre: 1.5, battery: 1.0}
