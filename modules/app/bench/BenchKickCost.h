#pragma once

// The compute cost of a kick (BenchKickCost.cpp): kick_plan_us, kick_cycle_us against whole-body FK.

#include <nlohmann/json.hpp>

#include "modules/app/bench/Benchmarks.h"
#include "motion/kinematics/BodyModel.h"

namespace splkit {

void benchKickCost(const BenchOptions& options, const motion::BodyModel& model,
                   const motion::JointAngles& stand, nlohmann::json& out);

}  // namespace splkit
