# The threads of splkit-robot (the NAO, or a robot process against the simulator's LoLA server). As
# threads.yaml, but the action thread is paced by LoLA's packets (the body's event body.cycle; its
# period is for the watchdog and for lockstep runs on the body's clock), and there is no ground truth:
# the robot's own state comes from localisation and the world model (TeamModel writes teamcomm.self).
threads:
  - name: action
    trigger: body.cycle
    period_ms: 12
    realtime: true
    priority: 50
    modules: [BodySensors, MotionEngine, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [GameController, TeamModel, TeamComm, HeadControl, TeamAllocator, GameStateLeds]
  - name: perception
    rate_hz: 30
    modules: [BodyCameras, VisionModule, Localisation, WorldModel]
watchdog:
  watch: [planning, perception]
  missed_cycles: 10
  report_to: action
