name: vision
description: Two robots face each other across a ball 1.5 m from each, stand, then step toward it (try --perception camera)
duration: 4
seed: 7
fidelity: kinematic
game: {referee: false}
ball: {at: [0.0, 0.2]}
cameras: {top: [640, 480], bottom: [320, 240], exposure: 1.0, colour_temperature: 5000, noise: 2.0, blur: 0.0}
teams:
  - number: 5
    jersey: blue
    robots: [{player: 1, at: [-1.5, 0.0, 0.0], pose: stand}]
  - number: 12
    jersey: red
    robots: [{player: 1, at: [1.5, 0.0, 3.1416], pose: stand}]
modules:
  MotionScript:
    steps:
      - {at: 2.0, walk: [0.15, 0.0, 0.0]}
      - {at: 3.5, walk: [0.0, 0.0, 0.0]}
