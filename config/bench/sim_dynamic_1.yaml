name: bench-dynamic-1
description: One NAO, dynamic, standing and moving its head and arms between two poses every second
duration: 20
seed: 1
fidelity: dynamic
game: {referee: false}
teams:
  - robots: [{player: 1, at: [-1.0, 0.0, 0.0], pose: stand}]
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: reach, duration: 0.5}
      - {at: 1.5, pose: stand, duration: 0.5}
      - {at: 2.5, pose: reach, duration: 0.5}
      - {at: 3.5, pose: stand, duration: 0.5}
      - {at: 4.5, pose: reach, duration: 0.5}
      - {at: 5.5, pose: stand, duration: 0.5}
      - {at: 6.5, pose: reach, duration: 0.5}
      - {at: 7.5, pose: stand, duration: 0.5}
      - {at: 8.5, pose: reach, duration: 0.5}
      - {at: 9.5, pose: stand, duration: 0.5}
      - {at: 10.5, pose: reach, duration: 0.5}
      - {at: 11.5, pose: stand, duration: 0.5}
      - {at: 12.5, pose: reach, duration: 0.5}
      - {at: 13.5, pose: stand, duration: 0.5}
      - {at: 14.5, pose: reach, duration: 0.5}
      - {at: 15.5, pose: stand, duration: 0.5}
      - {at: 16.5, pose: reach, duration: 0.5}
      - {at: 17.5, pose: stand, duration: 0.5}
      - {at: 18.5, pose: reach, duration: 0.5}
      - {at: 19.5, pose: stand, duration: 0.5}
