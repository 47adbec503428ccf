# Module parameter defaults. A robot file and a scenario can override any of them (later layers win).
modules:
  PoseMotion:
    safe_pose: crouch
    safe_duration: 1.0
    stiffness: 0.8
  MotionScript:
    steps: []
