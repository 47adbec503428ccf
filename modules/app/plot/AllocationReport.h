#pragma once
// What a simulated run records of the task allocator (behaviour.allocation of every robot): time left,
// energy spent, distance to go and subsumption per robot over time, the auctions' AHP fitness, and the
// event log (announce, bids, award, acks, failure, re-award, completion). It becomes the summary's
// "allocation" section and, with an output folder, PNG plots (SPEC.md 7.5).

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modules/behaviour/TeamAllocator.h"

namespace splkit {

class AllocationReport {
 public:
  void sample(double t, int robot, const AllocationStatus& status);
  bool empty() const { return robots_.empty(); }
  nlohmann::json summary() const;
  // Writes allocation_progress.png, allocation_fitness.png and allocation_subsumption.png; returns the
  // files written.
  std::vector<std::string> writePictures(const std::filesystem::path& folder) const;

 private:
  struct Trace {
    int player = 0;
    std::vector<double> t, timeLeft, energy, distance, subsumption;
    AllocationStatus last;
  };
  std::vector<nlohmann::json> mergedEvents() const;
  std::map<int, Trace> robots_;  // by robot index
};

}  // namespace splkit
