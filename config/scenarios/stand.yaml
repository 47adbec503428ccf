name: stand
description: One NAO (dynamic physics) stands up from the crouch, holds, and crouches again
duration: 8
seed: 1
fidelity: dynamic
game: {referee: false}
teams:
  - number: 5
    robots: [{player: 1, at: [-1.0, 0.0, 0.0], pose: crouch}]
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 2.0}
      - {at: 6.0, pose: crouch, duration: 1.5}
