name: fall_getup
description: One NAO (dynamic physics) walks, is pushed over forward and then backward, falls safely and gets up each time
duration: 70
seed: 6
fidelity: dynamic
game: {referee: false}
teams:
  - number: 5
    robots: [{player: 1, at: [-2.0, 0.0, 0.0], pose: stand}]
events:
  - {at: 4.0, robot: 1, fall: front}
  - {at: 36.0, robot: 1, fall: back}
modules:
  MotionScript:
    steps:
      - {at: 0.5, walk: [0.15, 0.0, 0.0]}
