name: failures
description: Three robots (kinematic) walk; robot 2 goes silent at 20 s, robot 3 falls at 30 s, robot 1 is kidnapped at 40 s
duration: 50
seed: 5
fidelity: kinematic
game: {state: playing}
teams:
  - number: 5
    robots:
      - {player: 1, at: [-4.0, 1.5, 0.0]}
      - {player: 2, at: [-4.0, 0.0, 0.0]}
      - {player: 3, at: [-4.0, -1.5, 0.0]}
events:
  - {at: 20, robot: 2, silent: true}
  - {at: 30, robot: 3, fall: front}
  - {at: 40, robot: 1, kidnap: [1.0, 2.0, 1.57]}
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 1.5}
      - {at: 3.0, walk: [0.1, 0.0, 0.0]}
