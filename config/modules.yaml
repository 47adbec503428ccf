# Module parameter defaults. A robot file and a scenario can override any of them (later layers win).
modules:
  MotionEngine:
    safe_pose: crouch
    safe_duration: 1.0
    stiffness: 0.8
  MotionScript:
    steps: []
  GameController:
    league: spl            # the protocol is configuration, never guessed from the bytes
    version: 18
    return_version: 4
    send_return: true
    return_interval: 0.5   # s; the rules allow at most 2 return packets a second
  TeamComm:
    game_budget: 1200      # packets per team per game when no GameController reports the budget
    floor: 14              # packets never spent: the margin for clocks and counts
    stoppage_seconds: 120  # counted time per half outside PLAYING (READY, SET) expected
    credit_cap: 3
    routine_reserve: 1
    allocation_borrow: 2
    min_routine_interval: 0.5
    min_allocation_interval: 0.1
    uncounted_interval: 1.0
    max_pending: 32
  VisionModule:
    top_size: [640, 480]     # the frames expected; others are logged as bad and skipped
    bottom_size: [320, 240]
    tilt_sigma: 0.01         # rad, camera tilt uncertainty in the percepts' covariances
    pixel_sigma: 1.5
    detect_lines: true       # lines, intersections, centre circle, penalty marks, goal posts
    detect_robots: true
    track_ball: true
    ball_max_distance: 8.0
    standing_height: 0.32    # m, torso height while no joint angles are known
  TruthPerception:
    top_size: [640, 480]     # the images the percepts' pixels refer to
    bottom_size: [320, 240]
    max_distance: 6.0        # m from the camera
    sigma: 0.01              # m, position noise (each axis) at the robot ...
    sigma_per_metre: 0.02    # ... plus this per metre of distance
    dropout: 0.0             # probability that a percept is missing
    min_line_length: 0.2     # m of a line in view to report it
    seed: 1                  # the simulator sets one per robot from the run's seed
