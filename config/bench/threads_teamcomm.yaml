# The default threads with the scripted auction traffic in planning (splkit bench teamcomm).
threads:
  - name: action
    period_ms: 12
    realtime: true
    priority: 50
    modules: [BodySensors, MotionEngine, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [GameController, TruthSelfState, TeamComm, AuctionTraffic, MotionScript]
external_keys: [sim.truth]
watchdog:
  watch: [planning]
  missed_cycles: 10
  report_to: action
