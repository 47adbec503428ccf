name: watchdog
description: Planning stops at 3 s; the watchdog trips and motion takes the safe stance (dynamic)
duration: 8
seed: 2
fidelity: dynamic
game: {referee: false}
teams:
  - number: 5
    robots: [{player: 1, at: [-1.0, 0.0, 0.0], pose: crouch}]
events:
  - {at: 3.0, robot: 1, pause: planning}
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 1.5}
