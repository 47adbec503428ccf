name: stand
description: One robot stands up from the crouch, holds, and crouches again (minimal body, no physics)
duration: 8
seed: 1
robot_model: nao_v6
body:
  initial_pose: crouch
  joint_noise_rad: 0.001
modules:
  MotionScript:
    steps:
      - {at: 0.5, pose: stand, duration: 2.0}
      - {at: 6.0, pose: crouch, duration: 1.5}
