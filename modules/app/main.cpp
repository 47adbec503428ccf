// The splkit program: one executable, subcommands (DESIGN.md, command-line contract). Each subcommand is a
// Command (Command.h) beside what it runs; this file parses the command line and reports errors.

#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "framework/Config.h"
#include "framework/Logging.h"
#include "modules/app/Command.h"

#ifndef SPLKIT_VERSION
#define SPLKIT_VERSION "0.0.0"
#endif

using namespace splkit;

int main(int argc, char** argv) {
  CLI::App app{"splkit: a robot program framework for RoboCup SPL teams, with a simulated NAO"};
  app.set_version_flag("--version", std::string("splkit ") + SPLKIT_VERSION);
  app.require_subcommand(1);
  GlobalOptions globals;
  app.add_option("--config", globals.configDir,
                 "Configuration folder (default: found beside the executable)");
  std::string logLevel;
  app.add_option("--log-level", logLevel,
                 "trace, debug, info, warn, error or off (default: $SPLKIT_LOG_LEVEL or info)");

  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(simCommand());
  commands.push_back(scenariosCommand());
  commands.push_back(modulesCommand());
  commands.push_back(benchCommand());
  commands.push_back(visionCommand());
  commands.push_back(renderCommand());
  commands.push_back(gcCommand());
  commands.push_back(ahpCommand());
  std::vector<CLI::App*> chosen;
  for (auto& c : commands)
    chosen.push_back(c->add(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!logLevel.empty()) {
    spdlog::level::level_enum level;
    if (!parseLogLevel(logLevel, level)) {
      std::cerr << "splkit: --log-level: unknown level '" << logLevel << "'\n";
      return 2;
    }
    setLogLevel(level);
  }
  try {
    for (std::size_t i = 0; i < commands.size(); ++i)
      if (*chosen[i]) return commands[i]->run(globals);
  } catch (const std::exception& e) {
    std::cerr << "splkit: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
