# The threads of splkit bench localisation: the default action thread; perception with localisation and
# the world model after vision (truth perception puts TruthPerception in place of BodyCameras and
# VisionModule and keeps the rest); planning with the team's model, head control and RouteWalker, which
# walks the listed players along seeded random waypoints steered by the simulator's truth (so the route
# does not depend on the localisation being measured). No TruthSelfState: TeamModel tells the team what
# the robot believes.
threads:
  - name: action
    period_ms: 12
    realtime: true
    priority: 50
    modules: [BodySensors, MotionEngine, BodyActuators]
  - name: planning
    rate_hz: 30
    modules: [GameController, TeamModel, TeamComm, HeadControl, RouteWalker]
  - name: perception
    rate_hz: 30
    modules: [BodyCameras, VisionModule, Localisation, WorldModel]
external_keys: [sim.truth, sim.robots]
watchdog:
  watch: [planning]
  missed_cycles: 10
  report_to: action
