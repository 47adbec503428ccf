# Which modules run in which thread, and how each thread is paced. The order inside a thread follows from
# the modules' declared inputs and outputs; the list order only breaks ties.
# Perception joins when the vision issue brings camera frames (it will be triggered by them).
threads:
  - name: action
    period_ms: 12          # the NAO V6 body cycle (LoLA)
    realtime: true         # SCHED_FIFO in real-time runs where permitted
    priority: 50
    modules: [BodySensors, PoseMotion, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [MotionScript]
# Written by the body's side of the run (the simulator's referee now, the GameController receiver later)
# and by the simulator's ground truth, for modules that read them.
external_keys: [gamecontroller.data, sim.truth]
watchdog:
  watch: [planning]
  missed_cycles: 10        # 1/3 s without a planning cycle: take the safe stance
  report_to: action
