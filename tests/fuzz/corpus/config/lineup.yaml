name: lineup
description: Seven against seven (kinematic) line up; the referee runs INITIAL, READY, SET and PLAYING
duration: 60
seed: 4
fidelity: kinematic
game: {state: initial, initial_seconds: 2, ready_seconds: 10, set_seconds: 3, kick_off: 0}
teams:
  - number: 5
    robots:
      - {player: 1, at: [-4.3, 0.0, 0.0]}
      - {player: 2, at: [-3.0, 1.2, 0.0]}
      - {player: 3, at: [-3.0, -1.2, 0.0]}
      - {player: 4, at: [-2.0, 0.0, 0.0]}
      - {player: 5, at: [-1.5, 2.0, 0.0]}
      - {player: 6, at: [-1.5, -2.0, 0.0]}
      - {player: 7, at: [-0.9, 0.0, 0.0]}
  - number: 12
    robots:
      - {player: 1, at: [4.3, 0.0, 3.1416]}
      - {player: 2, at: [3.0, 1.2, 3.1416]}
      - {player: 3, at: [3.0, -1.2, 3.1416]}
      - {player: 4, at: [2.0, 0.0, 3.1416]}
      - {player: 5, at: [1.5, 2.0, 3.1416]}
      - {player: 6, at: [1.5, -2.0, 3.1416]}
      - {player: 7, at: [1.0, 0.0, 3.1416]}
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 1.5}
