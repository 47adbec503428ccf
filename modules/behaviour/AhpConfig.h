#pragma once
// AHP judgements in configuration files: numbers or fractions ("1/9"), and pairwise matrices checked for
// reciprocity with the error pointing at the offending entry (file:line:column). Used by splkit ahp and
// by the TeamAllocator module's task natures.

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "framework/Config.h"

namespace splkit {

double readJudgement(const ConfigNode& node);
Eigen::MatrixXd readPairwiseMatrix(const ConfigNode& node, std::size_t n, const std::string& label);

}  // namespace splkit
