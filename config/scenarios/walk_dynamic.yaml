name: walk_dynamic
description: One NAO (dynamic physics) walks with the walk engine - forward, turning, sideways, back - and stops
duration: 40
seed: 4
fidelity: dynamic
game: {referee: false}
teams:
  - number: 5
    robots: [{player: 1, at: [-3.0, 0.0, 0.0], pose: stand}]
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 0.5}
      - {at: 1.5, walk: [0.2, 0.0, 0.0]}
      - {at: 12.0, walk: [0.15, 0.0, 0.5]}
      - {at: 20.0, walk: [0.0, 0.12, 0.0]}
      - {at: 27.0, walk: [-0.1, 0.0, 0.0]}
      - {at: 33.0, walk: [0.0, 0.0, -0.8]}
      - {at: 37.0, pose: stand, duration: 0.5}
