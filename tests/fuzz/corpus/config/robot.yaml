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
