// `splkit modules [NAME]`: every module the program can run, with its ports and its parameters (the
// code's defaults, ranges and what each does). Parameter defaults live in the code only; config/modules.yaml
// and the robot and scenario files override them, so this is where a newcomer reads them.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "framework/Module.h"
#include "framework/ModuleFactory.h"
#include "modules/app/CliChecks.h"
#include "modules/app/Command.h"
#include "modules/app/ModuleRegistry.h"

namespace splkit {

namespace {

// Numbers as %g, so a float's 0.8 does not read 0.800000011920929.
std::string valueText(const nlohmann::json& v) {
  if (!v.is_number_float()) return v.dump();
  char text[32];
  std::snprintf(text, sizeof text, "%g", v.get<double>());
  return text;
}

void printModule(const nlohmann::json& d) {
  std::printf("%s: %s\n", d["name"].get<std::string>().c_str(), d["description"].get<std::string>().c_str());
  for (const auto& p : d["inputs"])
    std::printf("  in   %-28s %s%s\n", p["key"].get<std::string>().c_str(),
                p["type"].get<std::string>().c_str(), p["optional"].get<bool>() ? " (optional)" : "");
  for (const auto& p : d["outputs"])
    std::printf("  out  %-28s %s\n", p["key"].get<std::string>().c_str(),
                p["type"].get<std::string>().c_str());
  for (const auto& p : d["parameters"]) {
    const std::string range = p["range"].get<std::string>();
    std::printf("  par  %-28s %s%s%s: %s\n", p["name"].get<std::string>().c_str(),
                valueText(p["value"]).c_str(), range.empty() ? "" : " in ", range.c_str(),
                p["description"].get<std::string>().c_str());
  }
  for (const auto& m : d["methods"])
    std::printf("  call %s: %s\n", m["signature"].get<std::string>().c_str(),
                m["description"].get<std::string>().c_str());
}

class ModulesCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("modules", "List the modules with their ports and parameter defaults");
    cmd->add_option("name", name_, "Only this module");
    cmd->add_flag("--json", json_, "As JSON (Module::describe)");
    return cmd;
  }
  int run(const GlobalOptions& /*globals*/) override {
    ModuleFactory factory;
    registerModules(factory);
    nlohmann::json all = nlohmann::json::array();
    for (const auto& entry : factory.entries())
      if (name_.empty() || entry.name == name_) all.push_back(entry.make()->describe());
    if (all.empty()) {
      std::vector<std::string> known;
      for (const auto& entry : factory.entries())
        known.push_back(entry.name);
      throw CommandLineError("unknown module '" + name_ + "' (modules: " + listOf(known) + ")");
    }
    if (json_) {
      std::cout << all.dump(2) << "\n";
      return 0;
    }
    for (const auto& d : all)
      printModule(d);
    return 0;
  }

 private:
  std::string name_;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> modulesCommand() {
  return std::make_unique<ModulesCommand>();
}

}  // namespace splkit
