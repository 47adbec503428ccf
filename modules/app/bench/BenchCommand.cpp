// `splkit bench NAME`.

#include <cstdio>

#include "modules/app/CliChecks.h"
#include "modules/app/Command.h"
#include "modules/app/OutputFolder.h"
#include "modules/app/Paths.h"
#include "modules/app/bench/Benchmarks.h"

namespace splkit {

namespace {

class BenchCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    auto* c = app.add_subcommand(
        "bench",
        "Run a benchmark (memory, controller, sim, teamcomm, allocation, walk, kick, vision, lola, "
        "localisation)");
    c->add_option(
         "name", name_,
         "memory | controller | sim | teamcomm | allocation | walk | kick | vision | lola | localisation")
        ->required()
        ->check(oneOf({"memory", "controller", "sim", "teamcomm", "allocation", "walk", "kick", "vision",
                       "lola", "localisation"}));
    c->add_option("--json", json_, "Write the figures as JSON to this file")->check(nonEmptyPath());
    seconds_ = c->add_option("--seconds", options_.seconds, "Seconds per timed phase (controller, lola)")
                   ->check(finiteWithin(0.5, 3600.0, "s"));
    c->add_flag("--quick", options_.quick, "Short run (smoke test)");
    c->add_option("--settings", options_.settings,
                  "vision: only these imaging settings (nominal, noisiest, darkest, bright, warm_3000K, "
                  "cool_8000K, blurred)")
        ->delimiter(',')
        ->check(oneOf({"nominal", "noisiest", "darkest", "bright", "warm_3000K", "cool_8000K", "blurred"}));
    return c;
  }

  int run(const GlobalOptions& globals) override {
    warnUnused();
    // A benchmark runs for minutes: a --json it cannot write is said before, not after.
    if (!json_.empty())
      if (const std::string problem = outputFileProblem(json_); !problem.empty())
        throw CommandLineError("--json " + json_ + ": " + problem);
    nlohmann::json result = measure(globals);
    result["benchmark"] = name_;
    if (!json_.empty()) {
      writeJsonFile(json_, result);
      std::printf("wrote %s\n", json_.c_str());
    }
    return 0;
  }

 private:
  // Flags the chosen benchmark does not read are legal (scripts pass one set to all) but worth a word.
  void warnUnused() const {
    if (seconds_->count() > 0 && name_ != "controller" && name_ != "lola")
      std::fprintf(stderr,
                   "splkit bench: warning: --seconds is only read by bench controller and bench lola\n");
    else if (seconds_->count() > 0 && options_.quick)
      std::fprintf(stderr, "splkit bench: warning: --quick times 1 s phases; --seconds is not read\n");
    if (!options_.settings.empty() && name_ != "vision")
      std::fprintf(stderr, "splkit bench: warning: --settings is only read by bench vision\n");
  }

  nlohmann::json measure(const GlobalOptions& globals) const {
    if (name_ == "memory") return benchMemory(options_);
    if (name_ == "controller") return benchController(options_);
    if (name_ == "allocation") return benchAllocation(options_);
    const auto config = findConfigDir(globals.configDir);
    if (name_ == "teamcomm") return benchTeamComm(options_, config);
    if (name_ == "walk") return benchWalk(options_, config);
    if (name_ == "kick") {
      BenchOptions o = options_;
      o.pictures = json_.empty() ? std::filesystem::path(".") : std::filesystem::path(json_).parent_path();
      if (o.pictures.empty()) o.pictures = ".";
      return benchKick(o, config);
    }
    if (name_ == "vision") return benchVision(options_, config);
    if (name_ == "lola") return benchLola(options_, config);
    if (name_ == "localisation") return benchLocalisation(options_, config);
    return benchSim(options_, config);
  }

  std::string name_, json_;
  BenchOptions options_;
  CLI::Option* seconds_ = nullptr;
};

}  // namespace

std::unique_ptr<Command> benchCommand() {
  return std::make_unique<BenchCommand>();
}

}  // namespace splkit
