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
