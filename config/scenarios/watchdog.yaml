name: watchdog
description: Planning stops at 3 s; the watchdog trips and motion takes the safe stance (minimal body)
duration: 8
seed: 2
robot_model: nao_v6
body:
  initial_pose: crouch
  joint_noise_rad: 0.001
faults:
  - {at: 3.0, pause: planning}
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 1.5}
