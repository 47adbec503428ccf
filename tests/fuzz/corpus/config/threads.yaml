# Which modules run in which thread, and how each thread is paced. The order inside a thread follows from
# the modules' declared inputs and outputs; the list order only breaks ties.
# Perception joins when the vision issue brings camera frames (it will be triggered by them).
threads:
  - name: action
    period_ms: 12          # the NAO V6 body cycle (LoLA)
    realtime: true         # SCHED_FIFO in real-time runs where permitted
    priority: 50
    modules: [BodySensors, MotionEngine, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [MotionScript]
watchdog:
  watch: [planning]
  missed_cycles: 10        # 1/3 s without a planning cycle: take the safe stance
  report_to: action
