# NAO V6 joints in LoLA order (FACTS.md 1; limits and speeds from qiBullet's nao.urdf and Aldebaran's
# joint pages). Right-side roll joints mirror the left ones. Hands are open fractions.
robot:
  name: NAO V6
  cycle_ms: 12
  joints:
    HeadYaw:        {lower: -2.0857, upper: 2.0857, speed: 8.27, effort: 1.547}
    HeadPitch:      {lower: -0.6720, upper: 0.5149, speed: 7.19, effort: 1.532}
    LShoulderPitch: {lower: -2.0857, upper: 2.0857, speed: 8.27, effort: 1.329}
    LShoulderRoll:  {lower: -0.3142, upper: 1.3265, speed: 7.19, effort: 1.783}
    LElbowYaw:      {lower: -2.0857, upper: 2.0857, speed: 8.27, effort: 1.547}
    LElbowRoll:     {lower: -1.5446, upper: -0.0349, speed: 7.19, effort: 1.532}
    LWristYaw:      {lower: -1.8239, upper: 1.8239, speed: 24.6, effort: 0.408}
    LHipYawPitch:   {lower: -1.1453, upper: 0.7407, speed: 4.16, effort: 3.348}
    LHipRoll:       {lower: -0.3794, upper: 0.7905, speed: 4.16, effort: 3.348}
    LHipPitch:      {lower: -1.5359, upper: 0.4840, speed: 6.40, effort: 3.023}
    LKneePitch:     {lower: -0.0923, upper: 2.1126, speed: 6.40, effort: 3.023}
    LAnklePitch:    {lower: -1.1894, upper: 0.9226, speed: 6.40, effort: 3.023}
    LAnkleRoll:     {lower: -0.3978, upper: 0.7690, speed: 4.16, effort: 3.348}
    RHipRoll:       {lower: -0.7905, upper: 0.3794, speed: 4.16, effort: 3.348}
    RHipPitch:      {lower: -1.5359, upper: 0.4840, speed: 6.40, effort: 3.023}
    RKneePitch:     {lower: -0.0923, upper: 2.1126, speed: 6.40, effort: 3.023}
    RAnklePitch:    {lower: -1.1894, upper: 0.9226, speed: 6.40, effort: 3.023}
    RAnkleRoll:     {lower: -0.7690, upper: 0.3978, speed: 4.16, effort: 3.348}
    RShoulderPitch: {lower: -2.0857, upper: 2.0857, speed: 8.27, effort: 1.329}
    RShoulderRoll:  {lower: -1.3265, upper: 0.3142, speed: 7.19, effort: 1.783}
    RElbowYaw:      {lower: -2.0857, upper: 2.0857, speed: 8.27, effort: 1.547}
    RElbowRoll:     {lower: 0.0349, upper: 1.5446, speed: 7.19, effort: 1.532}
    RWristYaw:      {lower: -1.8239, upper: 1.8239, speed: 24.6, effort: 0.408}
    LHand:          {lower: 0.0, upper: 1.0, speed: 8.33, effort: 0.292}
    RHand:          {lower: 0.0, upper: 1.0, speed: 8.33, effort: 0.292}
  poses:
    # Knees bent, arms at the sides: the pose the walk starts from.
    stand:
      LShoulderPitch: 1.5708
      LShoulderRoll: 0.15
      LElbowYaw: -1.2
      LElbowRoll: -0.5
      LHipPitch: -0.436
      LKneePitch: 0.873
      LAnklePitch: -0.436
      RHipPitch: -0.436
      RKneePitch: 0.873
      RAnklePitch: -0.436
      RShoulderPitch: 1.5708
      RShoulderRoll: -0.15
      RElbowYaw: 1.2
      RElbowRoll: 0.5
    # The stand with the head turned and the arms raised forward: for exercising the servos.
    reach:
      HeadYaw: 0.6
      HeadPitch: 0.2
      LShoulderPitch: 0.3
      LShoulderRoll: 0.3
      LElbowYaw: -1.2
      LElbowRoll: -0.5
      LHipPitch: -0.436
      LKneePitch: 0.873
      LAnklePitch: -0.436
      RHipPitch: -0.436
      RKneePitch: 0.873
      RAnklePitch: -0.436
      RShoulderPitch: 0.3
      RShoulderRoll: -0.3
      RElbowYaw: 1.2
      RElbowRoll: 0.5
    # Deep crouch, centre of mass low over the feet: the safe stance.
    crouch:
      LShoulderPitch: 1.0
      LShoulderRoll: 0.2
      LElbowRoll: -0.4
      LHipPitch: -0.90
      LKneePitch: 2.10
      LAnklePitch: -1.18
      RHipPitch: -0.90
      RKneePitch: 2.10
      RAnklePitch: -1.18
      RShoulderPitch: 1.0
      RShoulderRoll: -0.2
      RElbowRoll: 0.4
  # The body as a tree of links, each moved by the joint it is named after (FACTS.md 1: offsets from
  # Aldebaran's H25 docs, masses and centres of mass from qiBullet's nao.urdf). Every link frame is
  # parallel to the torso's at zero joint angles; `origin` is the joint's position in the parent link's
  # frame, `com` the centre of mass in the link's own frame. Collision shapes are primitives (`box`
  # half extents, `sphere` radius, `capsule_x`/`capsule_z` [radius, half length]) placed `at` a point of
  # the link frame; inertias come from the shapes (links without one: a small sphere).
  # RHipYawPitch is not one of LoLA's joints: it is geared to LHipYawPitch (one motor on the robot).
  links:
    torso:          {mass: 1.0496, com: [-0.00413, 0, 0.04342], shape: {box: [0.05, 0.07, 0.09], at: [-0.01, 0, 0.02]}}
    HeadYaw:        {parent: torso, origin: [0, 0, 0.1265], axis: [0, 0, 1], mass: 0.0784, com: [0, 0, -0.02742]}
    HeadPitch:      {parent: HeadYaw, origin: [0, 0, 0], axis: [0, 1, 0], mass: 0.6053, com: [-0.00112, 0, 0.05258], shape: {sphere: 0.065, at: [0, 0, 0.058]}}
    LShoulderPitch: {parent: torso, origin: [0, 0.098, 0.100], axis: [0, 1, 0], mass: 0.0930, com: [-0.00165, -0.02663, 0.00014]}
    LShoulderRoll:  {parent: LShoulderPitch, origin: [0, 0, 0], axis: [0, 0, 1], mass: 0.1578, com: [0.02455, 0.00563, 0.0033], shape: {capsule_x: [0.03, 0.03], at: [0.05, 0, 0]}}
    LElbowYaw:      {parent: LShoulderRoll, origin: [0.105, 0.015, 0], axis: [1, 0, 0], mass: 0.0648, com: [-0.02744, 0, -0.00014]}
    LElbowRoll:     {parent: LElbowYaw, origin: [0, 0, 0], axis: [0, 0, 1], mass: 0.0776, com: [0.02556, 0.00281, 0.00076], shape: {capsule_x: [0.025, 0.01], at: [0.03, 0, 0]}}
    LWristYaw:      {parent: LElbowRoll, origin: [0.05595, 0, 0], axis: [1, 0, 0], mass: 0.1853, com: [0.03434, -0.00088, 0.00308], shape: {capsule_x: [0.025, 0.02], at: [0.04, 0, 0]}}
    RShoulderPitch: {parent: torso, origin: [0, -0.098, 0.100], axis: [0, 1, 0], mass: 0.0930, com: [-0.00165, 0.02663, 0.00014]}
    RShoulderRoll:  {parent: RShoulderPitch, origin: [0, 0, 0], axis: [0, 0, 1], mass: 0.1578, com: [0.02455, -0.00563, 0.0033], shape: {capsule_x: [0.03, 0.03], at: [0.05, 0, 0]}}
    RElbowYaw:      {parent: RShoulderRoll, origin: [0.105, -0.015, 0], axis: [1, 0, 0], mass: 0.0648, com: [-0.02744, 0, -0.00014]}
    RElbowRoll:     {parent: RElbowYaw, origin: [0, 0, 0], axis: [0, 0, 1], mass: 0.0776, com: [0.02556, -0.00281, 0.00076], shape: {capsule_x: [0.025, 0.01], at: [0.03, 0, 0]}}
    RWristYaw:      {parent: RElbowRoll, origin: [0.05595, 0, 0], axis: [1, 0, 0], mass: 0.1853, com: [0.03434, 0.00088, 0.00308], shape: {capsule_x: [0.025, 0.02], at: [0.04, 0, 0]}}
    LHipYawPitch:   {parent: torso, origin: [0, 0.050, -0.085], axis: [0, 0.70710678, -0.70710678], mass: 0.0698, com: [-0.00781, -0.01114, 0.02661]}
    LHipRoll:       {parent: LHipYawPitch, origin: [0, 0, 0], axis: [1, 0, 0], mass: 0.1405, com: [-0.01549, 0.00029, -0.00515]}
    LHipPitch:      {parent: LHipRoll, origin: [0, 0, 0], axis: [0, 1, 0], mass: 0.3897, com: [0.00138, 0.00221, -0.05373], shape: {capsule_z: [0.04, 0.02], at: [0, 0, -0.05]}}
    LKneePitch:     {parent: LHipPitch, origin: [0, 0, -0.100], axis: [0, 1, 0], mass: 0.3014, com: [0.00453, 0.00225, -0.04936], shape: {capsule_z: [0.035, 0.02], at: [0, 0, -0.05]}}
    LAnklePitch:    {parent: LKneePitch, origin: [0, 0, -0.1029], axis: [0, 1, 0], mass: 0.1342, com: [0.00045, 0.00029, 0.00685]}
    LAnkleRoll:     {parent: LAnklePitch, origin: [0, 0, 0], axis: [1, 0, 0], mass: 0.1718, com: [0.02542, 0.0033, -0.03239], shape: {box: [0.08, 0.0444, 0.01], at: [0.02, 0, -0.03519]}}
    RHipYawPitch:   {parent: torso, origin: [0, -0.050, -0.085], axis: [0, 0.70710678, 0.70710678], mass: 0.0698, com: [-0.00781, 0.01114, 0.02661], geared_to: LHipYawPitch}
    RHipRoll:       {parent: RHipYawPitch, origin: [0, 0, 0], axis: [1, 0, 0], mass: 0.1405, com: [-0.01549, -0.00029, -0.00515]}
    RHipPitch:      {parent: RHipRoll, origin: [0, 0, 0], axis: [0, 1, 0], mass: 0.3897, com: [0.00138, -0.00221, -0.05373], shape: {capsule_z: [0.04, 0.02], at: [0, 0, -0.05]}}
    RKneePitch:     {parent: RHipPitch, origin: [0, 0, -0.100], axis: [0, 1, 0], mass: 0.3014, com: [0.00453, -0.00225, -0.04936], shape: {capsule_z: [0.035, 0.02], at: [0, 0, -0.05]}}
    RAnklePitch:    {parent: RKneePitch, origin: [0, 0, -0.1029], axis: [0, 1, 0], mass: 0.1342, com: [0.00045, -0.00029, 0.00685]}
    RAnkleRoll:     {parent: RAnklePitch, origin: [0, 0, 0], axis: [1, 0, 0], mass: 0.1718, com: [0.02542, -0.0033, -0.03239], shape: {box: [0.08, 0.0444, 0.01], at: [0.02, 0, -0.03519]}}
