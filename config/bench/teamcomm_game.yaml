name: bench-teamcomm-game
description: A whole game, seven against seven (kinematic), with auction traffic on a lossy radio (splkit bench teamcomm)
duration: 1400
seed: 7
fidelity: kinematic
threads: bench/threads_teamcomm.yaml
game: {state: initial, initial_seconds: 10, ready_seconds: 45, set_seconds: 5, half_seconds: 600}
network: {loss: 0.1, delay: 0.005, jitter: 0.02, duplicate: 0.01, reorder: 0.02, reorder_delay: 0.1,
          corrupt: 0.01, gamecontroller: {loss: 0.05}}
teams:
  - number: 5
    robots:
      - {player: 1, at: [-3.6, 0.0, 0.0], pose: stand}
      - {player: 2, at: [-3.0, 1.2, 0.0], pose: stand}
      - {player: 3, at: [-3.0, -1.2, 0.0], pose: stand}
      - {player: 4, at: [-2.0, 0.0, 0.0], pose: stand}
      - {player: 5, at: [-1.5, 2.0, 0.0], pose: stand}
      - {player: 6, at: [-1.5, -2.0, 0.0], pose: stand}
      - {player: 7, at: [-0.9, 0.0, 0.0], pose: stand}
  - number: 12
    robots:
      - {player: 1, at: [3.6, 0.0, 3.1416], pose: stand}
      - {player: 2, at: [3.0, 1.2, 3.1416], pose: stand}
      - {player: 3, at: [3.0, -1.2, 3.1416], pose: stand}
      - {player: 4, at: [2.0, 0.0, 3.1416], pose: stand}
      - {player: 5, at: [1.5, 2.0, 3.1416], pose: stand}
      - {player: 6, at: [1.5, -2.0, 3.1416], pose: stand}
      - {player: 7, at: [1.0, 0.0, 3.1416], pose: stand}
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 1.5}
      # Slow circles, so the referee sees every robot move.
      - {at: 20, walk: [0.1, 0.0, 0.2]}
  AuctionTraffic:
    announce_interval: 30   # a task auction every 30 s per team
    ack_interval: 10
    ack_timeout: 30
