#pragma once

// Poses that would explain part of one frame by themselves, for putting particles where the robot may
// be after a kidnap: an L or T (with its direction) against every field junction of its type, the centre
// circle with the halfway line through it (two poses), two posts of one goal (both goals, both ways
// round), and a penalty mark with a line's direction (both marks, four headings). Poses off the carpet
// are dropped, near duplicates merged; the rest are ranked by how many of the frame's other
// observations they explain (then by the order they were made in), and capped.

#include <cstddef>
#include <vector>

#include "perception/localisation/FieldLandmarks.h"
#include "perception/localisation/Observations.h"
#include "perception/localisation/Pose2.h"

namespace splkit::localisation {

std::vector<Pose2> poseCandidates(const ObservationSet& set, const FieldLandmarks& landmarks,
                                  std::size_t max = 32);

}  // namespace splkit::localisation
