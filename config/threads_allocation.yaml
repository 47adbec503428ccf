# The default threads with the hybrid task allocator in planning instead of the scripted motion: it
# reads the team's messages, posts its own, and walks the robot to the task it performs.
threads:
  - name: action
    period_ms: 12
    realtime: true
    priority: 50
    modules: [BodySensors, MotionEngine, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [GameController, TruthSelfState, TeamComm, TeamAllocator]
external_keys: [sim.truth]
watchdog:
  watch: [planning]
  missed_cycles: 10
  report_to: action
