#pragma once

// The sections of a scenario file that only set options of the simulator (sensors, kinematic stand-in,
// radio, cameras), and the number lists every section uses: split from Scenario.cpp to keep it readable.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "modules/app/Scenario.h"

namespace splkit {

// A list of exactly N numbers, each within [-100, 100] (metres, radians, m/s on and near a field).
template <std::size_t N>
inline Eigen::Matrix<double, static_cast<int>(N), 1> scenarioNumbers(const ConfigNode& n, const char* what) {
  if (!n.isSequence() || n.elements().size() != N) n.fail(std::string("expected ") + what);
  Eigen::Matrix<double, static_cast<int>(N), 1> v;
  for (std::size_t i = 0; i < N; ++i)
    v[static_cast<Eigen::Index>(i)] = n.elements()[i].asInRange<double>(-100.0, 100.0);
  return v;
}

void parseSensorsSection(const ConfigNode& n, SensorNoise& noise);
void parseKinematicSection(const ConfigNode& k, KinematicOptions& o);
// The team messages' link and the GameController's (the same air unless `gamecontroller:` says).
void parseNetworkSection(const ConfigNode& n, LinkOptions& network, LinkOptions& gameController);
void parseCamerasSection(const ConfigNode& c, SimCameraSettings& cameras);
// pictures: {localisation: [robot, ...]}: 1-based positions among the scenario's robotCount robots, each
// at most once; stored 0-based.
void parsePicturesSection(const ConfigNode& p, std::size_t robotCount, std::vector<int>& localisation);

}  // namespace splkit
