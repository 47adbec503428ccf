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
    # Sitting on the ground, knees up, arms forward over them: the pose a robot is set down in by hand.
    # The hips bend only 88 degrees, so the torso leans back and the model tips onto its back from it
    # unless something holds it.
    sit:
      HeadPitch: 0.2
      LShoulderPitch: 0.9
      LShoulderRoll: 0.15
      LElbowYaw: -0.6
      LElbowRoll: -0.9
      LHipPitch: -1.5
      LKneePitch: 1.1
      LAnklePitch: 0.4
      RShoulderPitch: 0.9
      RShoulderRoll: -0.15
      RElbowYaw: 0.6
      RElbowRoll: 0.9
      RHipPitch: -1.5
      RKneePitch: 1.1
      RAnklePitch: 0.4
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
  # Key frame motions (motion::KeyframeMotion): each frame moves the joints it names to their angles in at
  # least `duration` seconds (stretched where a joint would exceed its speed) at `stiffness`; joints a frame
  # leaves out hold; `pose` starts a frame from a key pose; `symmetric: true` mirrors every left joint to
  # its right twin (rolls and yaws change sign) unless the frame names the twin itself; `{motion: NAME}`
  # splices in an earlier motion's frames. The first frame starts from the measured angles.
  motions:
    # Protective falls, taken when a fall is detected: forward (and sideways) the arms reach forward to
    # meet the ground first and the head is tilted back; backward the chin goes to the chest and the
    # knees bend. Stiffness drops once the pose is reached so the arms give at impact.
    fall_front:
      - {duration: 0.05, stiffness: 0.6, symmetric: true, joints: {HeadYaw: 0.0, HeadPitch: -0.67, LShoulderPitch: -0.1, LShoulderRoll: 0.25, LElbowYaw: -1.0, LElbowRoll: -0.35, LWristYaw: 0.0, LHipPitch: -0.6, LKneePitch: 1.2, LAnklePitch: -0.5}}
      - {duration: 1.0, stiffness: 0.2, joints: {}}
    fall_back:
      - {duration: 0.05, stiffness: 0.6, symmetric: true, joints: {HeadYaw: 0.0, HeadPitch: 0.5, LShoulderPitch: 0.8, LShoulderRoll: 0.3, LElbowYaw: -1.0, LElbowRoll: -0.4, LWristYaw: 0.0, LHipPitch: -1.2, LKneePitch: 2.1, LAnklePitch: -0.8}}
      - {duration: 1.0, stiffness: 0.2, joints: {}}
    # From the belly (about 9 s in the simulator): arms out and forearms forward, the hips lift the chest so the
    # upper arms come under the shoulders (propped on the forearms), the knees come under the hips, the arms
    # straighten (hands and knees), the toes tuck and the knees lift (a pike with the heels down), the legs
    # swing forward spread wide with the hip yaw-pitch joint so the feet come under the hips (hands and feet,
    # back flat), the legs close while the hands still carry part of the weight, the weight moves back onto the
    # feet, the torso rises on straight legs, and the knees bend into the stand. The arms are too weak (1.3 N m
    # at the shoulder) to lift the body; every phase loads them along their length and leaves the lifting to the
    # hips and legs. The frames' times are minimums, most stretched by the joints' speed limits: at 0.4 of their
    # first times (those gave 18 s) every simulated get-up from the front, back and sides still succeeds (at 0.3
    # too through MotionEngine, but a get-up trial from a perturbed pose on the back, without retries, fell).
    getup_front:
      - {duration: 0.2, symmetric: true, joints: {HeadPitch: -0.6, LShoulderPitch: 1.57, LShoulderRoll: 1.3, LElbowYaw: -1.57, LElbowRoll: -0.05, LHipPitch: 0, LKneePitch: 0, LAnklePitch: 0}}
      - {duration: 0.2, symmetric: true, joints: {LShoulderPitch: 0.3}}
      - {duration: 0.2, symmetric: true, joints: {LElbowRoll: -1.5}}
      - {duration: 0.32, symmetric: true, joints: {LHipPitch: 0.48}}
      - {duration: 0.4, symmetric: true, joints: {LShoulderRoll: 0.1}}
      - {duration: 0.4, symmetric: true, joints: {LHipPitch: -1.53, LKneePitch: 1.6, LAnklePitch: 0.9}}
      - {duration: 0.4, symmetric: true, joints: {LElbowRoll: -0.05, LShoulderPitch: -0.2}}
      - {duration: 0.32, symmetric: true, joints: {LAnklePitch: -1.18}}
      - {duration: 0.4, symmetric: true, joints: {LKneePitch: 0.3}}
      - {duration: 0.4, symmetric: true, joints: {LKneePitch: 0.0, LAnklePitch: -0.7}}
      - {duration: 1, symmetric: true, joints: {LHipYawPitch: -0.57, LHipRoll: -0.375, LHipPitch: -1.529, LKneePitch: -0.09, LAnklePitch: 0.741, LAnkleRoll: -0.142, LShoulderPitch: -1.2}}
      - {duration: 0.4, symmetric: true, joints: {}}
      - {duration: 0.6, symmetric: true, joints: {LAnklePitch: 0.2, LShoulderPitch: 0.0}}
      - {duration: 0.8, symmetric: true, joints: {LHipYawPitch: 0.0, LHipRoll: 0.0, LAnkleRoll: 0.0, LAnklePitch: 0.1}}
      - {duration: 0.4, symmetric: true, joints: {LAnklePitch: 0.4, LShoulderPitch: -0.4}}
      - {duration: 0.8, symmetric: true, pose: stand, joints: {LHipPitch: -0.1, LKneePitch: 0.2, LAnklePitch: -0.1}}
      - {duration: 0.4, symmetric: true, joints: {}}
      - {duration: 0.4, pose: stand}
    # From the back: a twisting roll onto the belly (tuned in the simulator with CMA-ES from several
    # starting poses and headings), the limbs laid out flat, then the get-up from the front.
    getup_back:
      - {duration: 0.44, joints: {HeadPitch: -0.096, HeadYaw: -2.085, LShoulderPitch: -1.458, LShoulderRoll: 0.869, LElbowYaw: 0.894, LElbowRoll: -0.688, RShoulderPitch: -1.371, RShoulderRoll: -1.052, RElbowYaw: -1.651, RElbowRoll: 0.679, LHipYawPitch: -0.391, LHipRoll: 0.385, LHipPitch: -0.367, LKneePitch: 0.111, LAnklePitch: -1.188, LAnkleRoll: -0.267, RHipRoll: -0.694, RHipPitch: -0.246, RKneePitch: 0.316, RAnklePitch: -1.188, RAnkleRoll: 0.072}}
      - {duration: 1.24, joints: {HeadPitch: 0.456, HeadYaw: -1.831, LShoulderPitch: -1.351, LShoulderRoll: 0.232, LElbowYaw: -1.740, LElbowRoll: -1.053, RShoulderPitch: -1.347, RShoulderRoll: -0.967, RElbowYaw: -0.206, RElbowRoll: 0.579, LHipYawPitch: 0.107, LHipRoll: 0.144, LHipPitch: 0.323, LKneePitch: 0.722, LAnklePitch: 0.864, LAnkleRoll: -0.214, RHipRoll: -0.789, RHipPitch: -0.919, RKneePitch: 1.518, RAnklePitch: 0.922, RAnkleRoll: -0.747}}
      - {duration: 0.81, joints: {HeadPitch: -0.511, HeadYaw: -2.085, LShoulderPitch: -2.085, LShoulderRoll: 0.190, LElbowYaw: -0.242, LElbowRoll: -1.214, RShoulderPitch: 1.438, RShoulderRoll: 0.069, RElbowYaw: -0.575, RElbowRoll: 0.364, LHipYawPitch: 0.740, LHipRoll: -0.184, LHipPitch: -0.731, LKneePitch: 0.177, LAnklePitch: 0.755, LAnkleRoll: 0.402, RHipRoll: 0.080, RHipPitch: 0.478, RKneePitch: 0.589, RAnklePitch: -0.405, RAnkleRoll: -0.765}}
      - {duration: 1.5, stiffness: 0.3, joints: {}}
      - {duration: 0.6, symmetric: true, joints: {HeadYaw: 0.0, HeadPitch: -0.3, LShoulderRoll: 1.3, LElbowYaw: -1.57, LElbowRoll: -0.05, LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKneePitch: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}}
      - {motion: getup_front}
    # From a side: the arms swing back behind the torso, the head tips back and the legs stretch a
    # little back, so the weight comes behind the torso and the robot rolls onto its back; the next
    # attempt is the get-up from the back. (Rolling onto the belly with the arms forward and the legs
    # tucked stopped on the side in one of eight simulated starts; this way, none.)
    getup_side:
      - {duration: 0.6, symmetric: true, joints: {HeadYaw: 0.0, HeadPitch: -0.6, LShoulderPitch: 1.9, LShoulderRoll: 0.3, LElbowYaw: 0.0, LElbowRoll: -0.05, LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.4, LKneePitch: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}}
      - {duration: 1.0, symmetric: true, joints: {}}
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
