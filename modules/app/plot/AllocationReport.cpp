#include "modules/app/plot/AllocationReport.h"

#include <algorithm>
#include <cstdio>

#include "modules/app/plot/Plot.h"

namespace splkit {

void AllocationReport::sample(double t, int robot, const AllocationStatus& status) {
  Trace& tr = robots_[robot];
  tr.player = status.player;
  tr.t.push_back(t);
  tr.timeLeft.push_back(status.timeLeft);
  tr.energy.push_back(status.energySpent);
  tr.distance.push_back(status.distanceToGo);
  tr.subsumption.push_back(status.subsumption);
  tr.last = status;
}

std::vector<nlohmann::json> AllocationReport::mergedEvents() const {
  std::vector<nlohmann::json> all;
  for (const auto& [robot, tr] : robots_) {
    for (const AllocationEventRecord& e : tr.last.events) {
      all.push_back({{"time", e.time},
                     {"by", tr.player},
                     {"event", e.kind},
                     {"task", std::to_string(e.origin) + "." + std::to_string(e.serial)},
                     {"round", e.round},
                     {"robot", e.robot},
                     {"detail", e.detail}});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    if (a["time"].get<double>() != b["time"].get<double>())
      return a["time"].get<double>() < b["time"].get<double>();
    return a["by"].get<int>() < b["by"].get<int>();
  });
  return all;
}

nlohmann::json AllocationReport::summary() const {
  nlohmann::json robots = nlohmann::json::array();
  nlohmann::json decisions = nlohmann::json::array();
  for (const auto& [robot, tr] : robots_) {
    robots.push_back({{"robot", robot + 1},
                      {"player", tr.player},
                      {"energy_spent", tr.last.energySpent},
                      {"active_at_end", tr.last.active},
                      {"messages_sent", tr.last.messagesSent},
                      {"can_bid", tr.last.canBid},
                      {"cannot_bid_because", tr.last.cannotBidBecause}});
    for (const AllocationDecisionRecord& d : tr.last.decisions) {
      nlohmann::json fitness = nlohmann::json::object();
      for (std::size_t i = 0; i < d.bidders.size() && i < d.fitness.size(); ++i)
        fitness[std::to_string(d.bidders[i])] = d.fitness[i];
      decisions.push_back({{"time", d.time},
                           {"auctioneer", tr.player},
                           {"task", std::to_string(d.origin) + "." + std::to_string(d.serial)},
                           {"round", d.round},
                           {"winner", d.winner},
                           {"fitness", fitness}});
    }
  }
  nlohmann::json events = nlohmann::json::array();
  for (nlohmann::json& e : mergedEvents())
    events.push_back(std::move(e));
  return {{"robots", robots}, {"decisions", decisions}, {"events", events}};
}

std::vector<std::string> AllocationReport::writePictures(const std::filesystem::path& folder) const {
  std::vector<std::string> written;
  if (robots_.empty()) return written;
  // Markers: the moments that matter (a failure noticed, a re-award, a completion), once each.
  std::vector<plot::Marker> markers;
  for (const nlohmann::json& e : mergedEvents()) {
    const std::string kind = e["event"].get<std::string>();
    if (kind != "failure" && kind != "re-award" && kind != "completion" && kind != "award") continue;
    char label[64];
    std::snprintf(label, sizeof label, "%s r%d", kind.c_str(), e["robot"].get<int>());
    const double t = e["time"].get<double>();
    const bool seen = std::any_of(markers.begin(), markers.end(), [&](const plot::Marker& m) {
      return m.label == label && std::abs(m.x - t) < 1.0;
    });
    if (!seen) markers.push_back({t, label});
  }
  auto chart = [&](const char* title, const char* yLabel, auto member) {
    plot::Chart c;
    c.title = title;
    c.xLabel = "time (s)";
    c.yLabel = yLabel;
    c.markers = markers;
    for (const auto& [robot, tr] : robots_) {
      plot::Series s;
      s.label = "robot " + std::to_string(tr.player);
      s.x = tr.t;
      s.y = tr.*member;
      c.series.push_back(std::move(s));
    }
    return c;
  };
  const auto progress = folder / "allocation_progress.png";
  plot::writeCharts(progress,
                    {chart("Time left to the goal", "s", &Trace::timeLeft),
                     chart("Energy spent", "energy (factor x m)", &Trace::energy),
                     chart("Distance to go", "m", &Trace::distance)},
                    1, 1100, 380);
  written.push_back(progress.string());
  const auto sub = folder / "allocation_subsumption.png";
  plot::writeChart(sub,
                   chart("Subsumption S of the active task (behaviour layer)", "S", &Trace::subsumption));
  written.push_back(sub.string());
  std::vector<plot::Bar> bars;
  for (const auto& [robot, tr] : robots_) {
    for (const AllocationDecisionRecord& d : tr.last.decisions) {
      for (std::size_t i = 0; i < d.bidders.size() && i < d.fitness.size(); ++i) {
        bars.push_back({"task " + std::to_string(d.origin) + "." + std::to_string(d.serial) + " round " +
                            std::to_string(d.round) + ": r" + std::to_string(d.bidders[i]),
                        d.fitness[i]});
      }
    }
  }
  if (!bars.empty()) {
    const auto fit = folder / "allocation_fitness.png";
    plot::writeBars(fit, "AHP fitness per robot in each auction", "fitness v = S w", bars,
                    std::max(720, 90 * static_cast<int>(bars.size())), 480);
    written.push_back(fit.string());
  }
  return written;
}

}  // namespace splkit
