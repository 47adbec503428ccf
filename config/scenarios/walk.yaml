name: walk
description: One robot (kinematic) stands, walks forward, turns while walking, and stops
duration: 20
seed: 3
fidelity: kinematic
game: {state: playing}
ball: {at: [2.0, 1.0]}
teams:
  - number: 5
    robots: [{player: 1, at: [-3.0, 0.0, 0.0], pose: crouch}]
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 1.5}
      - {at: 3.0, walk: [0.2, 0.0, 0.0]}
      - {at: 10.0, walk: [0.15, 0.0, 0.3]}
      - {at: 16.0, walk: [0.0, 0.0, 0.0]}
