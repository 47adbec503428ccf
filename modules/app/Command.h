#pragma once

// One subcommand of the splkit program: it declares its flags on the command line and runs when chosen.
// main.cpp lists the commands; each lives beside what it runs (the simulator's here, the tools' in
// tools/, the benchmarks' in bench/).

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "modules/app/OutputFile.h"

namespace splkit {

// Flags every subcommand shares.
struct GlobalOptions {
  std::string configDir;  // empty: found beside the executable (Paths.h)
};

class Command {
 public:
  virtual ~Command() = default;
  // Adds the subcommand and its flags to `app`; returns it (it is "chosen" when parsed).
  virtual CLI::App* add(CLI::App& app) = 0;
  // Runs after parsing; returns the exit status. Throws on bad input (main reports it).
  virtual int run(const GlobalOptions& globals) = 0;
};

std::unique_ptr<Command> simCommand();
std::unique_ptr<Command> scenariosCommand();
std::unique_ptr<Command> modulesCommand();
std::unique_ptr<Command> benchCommand();
std::unique_ptr<Command> visionCommand();
std::unique_ptr<Command> renderCommand();
std::unique_ptr<Command> gcCommand();
std::unique_ptr<Command> ahpCommand();
std::unique_ptr<Command> trainBallCommand();

}  // namespace splkit
