# SPL 2025 field, ball and goal (FACTS.md 3; RoboCup-SPL rule book 2025). Metres, kilograms, seconds.
field:
  name: SPL 2025
  length: 9.0              # between line centres
  width: 6.0
  border: 0.7              # carpet beyond the lines on every side (carpet 10.4 x 7.4)
  line_width: 0.05
  goal_area: {length: 0.6, width: 2.2}
  penalty_area: {length: 1.65, width: 4.0}
  penalty_mark: {distance: 1.3, size: 0.1}
  centre_circle_diameter: 1.5
  goal:
    inner_width: 1.5
    depth: 0.5
    height: 0.8
    post_diameter: 0.1
  ball:
    radius: 0.05
    mass: 0.044
    rolling_deceleration: 0.33   # m/s^2 on SPL turf: 0.30-0.35 (B-Human 0.35 in ballSpecification, 0.30 in kick table)
    friction: 0.8                # ball-carpet sliding friction, so the ball rolls rather than skids
    restitution: 0.5
  carpet:
    friction: 1.0
