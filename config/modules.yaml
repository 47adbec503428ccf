# Module parameters for every robot, over the defaults in the code. The code is the one source of truth
# for a default: `splkit modules` lists every module's parameters with their defaults, ranges and what
# each does. Set a parameter here only to change it for all robots (a robot file and a scenario can
# override it again: later layers win); a test refuses an entry that restates the code's default.
#
#   modules:
#     MotionEngine:
#       safe_pose: sit
#       walk: {step_height: 0.018, max_forward: 0.25}
modules: {}
