#pragma once

// The robot description (config/robots/*.yaml) as the plain BodyModel the motion kinematics work on.

#include "modules/robot/RobotDescription.h"
#include "motion/kinematics/BodyModel.h"

namespace splkit {

// Links, joint limits and speeds carry over; the sole centre is the bottom face centre of the LAnkleRoll
// link's box (NAO: (0.02, 0, -0.04519)). Throws std::invalid_argument when the description lacks what the
// kinematics need (the leg links, the foot box) or is not shaped as BodyModel::finalize() requires.
motion::BodyModel kinematicModel(const RobotDescription& robot);

}  // namespace splkit
