# Which modules run in which thread, and how each thread is paced. The order inside a thread follows from
# the modules' declared inputs and outputs; the list order only breaks ties.
# Perception runs at the cameras' 30 Hz. Its modules are the cameras (BodyCameras: the body's new frames
# into memory) and the camera pipeline (VisionModule); a simulated run in truth perception (the
# simulator's default) puts TruthPerception in their place, which writes the same percepts from the
# ground truth, so the rest of the program is the same in both modes. Localisation and the world model
# follow in the same thread; planning holds the team's model (which tells the team what the robot
# believes: no ground truth reaches the team from this file) and head control.
threads:
  - name: action
    period_ms: 12          # the NAO V6 body cycle (LoLA)
    realtime: true         # SCHED_FIFO in real-time runs where permitted
    priority: 50
    modules: [BodySensors, MotionEngine, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [GameController, TeamModel, TeamComm, HeadControl, MotionScript]
  - name: perception
    rate_hz: 30
    modules: [BodyCameras, VisionModule, Localisation, WorldModel]
# Written by the simulator's side of the run (ground truth), for modules that read it. GameController
# packets arrive as bytes over the run's network (UDP, or the simulated radio) and the GameController
# module writes gamecontroller.data.
external_keys: [sim.truth, sim.robots]
watchdog:
  watch: [planning]
  missed_cycles: 10        # 1/3 s without a planning cycle: take the safe stance
  report_to: action
