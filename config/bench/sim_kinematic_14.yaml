name: bench-kinematic-14
description: Seven against seven, kinematic, playing; every robot stands and moves its arms between two poses
duration: 10
seed: 1
fidelity: kinematic
game: {state: playing}
teams:
  - number: 5
    robots:
      - {player: 1, at: [-4.3, 0.0, 0.0], pose: stand}
      - {player: 2, at: [-3.0, 1.2, 0.0], pose: stand}
      - {player: 3, at: [-3.0, -1.2, 0.0], pose: stand}
      - {player: 4, at: [-2.0, 0.0, 0.0], pose: stand}
      - {player: 5, at: [-1.5, 2.0, 0.0], pose: stand}
      - {player: 6, at: [-1.5, -2.0, 0.0], pose: stand}
      - {player: 7, at: [-0.9, 0.0, 0.0], pose: stand}
  - number: 12
    robots:
      - {player: 1, at: [4.3, 0.0, 3.1416], pose: stand}
      - {player: 2, at: [3.0, 1.2, 3.1416], pose: stand}
      - {player: 3, at: [3.0, -1.2, 3.1416], pose: stand}
      - {player: 4, at: [2.0, 0.0, 3.1416], pose: stand}
      - {player: 5, at: [1.5, 2.0, 3.1416], pose: stand}
      - {player: 6, at: [1.5, -2.0, 3.1416], pose: stand}
      - {player: 7, at: [1.0, 0.0, 3.1416], pose: stand}
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: reach, duration: 0.5}
      - {at: 2.0, pose: stand, duration: 0.5}
      - {at: 3.5, pose: reach, duration: 0.5}
      - {at: 5.0, pose: stand, duration: 0.5}
      - {at: 6.5, pose: reach, duration: 0.5}
      - {at: 8.0, pose: stand, duration: 0.5}
