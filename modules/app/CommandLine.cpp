#include "modules/app/CommandLine.h"

#include <cxxabi.h>
#include <yaml-cpp/exceptions.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <ostream>
#include <system_error>
#include <typeinfo>
#include <vector>

#include "framework/Logging.h"
#include "modules/app/CliChecks.h"
#include "modules/app/Command.h"

namespace splkit {

namespace {

constexpr int kBadInput = 1;
constexpr int kBadCommandLine = 2;

// The subcommands the parser reached, outermost first ("gc decode"), and the innermost one's App.
struct Reached {
  std::string path;
  const CLI::App* app = nullptr;
};

Reached reached(const CLI::App& root) {
  Reached r{"", &root};
  for (;;) {
    const auto subs = r.app->get_subcommands();
    if (subs.empty()) return r;
    r.app = subs.back();
    r.path += (r.path.empty() ? "" : " ") + r.app->get_name();
  }
}

std::string subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return listOf(names);
}

bool isFlag(const std::string& arg) {
  return arg.size() > 1 && arg[0] == '-';
}

std::string argText(const std::string& text) {
  constexpr std::size_t kShown = 40;
  return "'" + (text.size() > kShown ? text.substr(0, kShown) + "..." : text) + "'";
}

// "A subcommand is required", "name is required".
std::string requiredText(const Reached& at, const std::string& what, const std::string& help) {
  const std::vector<std::string> extras = at.app->remaining();
  if (what.rfind("A subcommand", 0) == 0) {
    if (!extras.empty() && isFlag(extras.front()))
      return "unknown flag " + argText(extras.front()) + " " + help;
    const std::string legal = "(subcommands: " + subcommandNames(*at.app) + ")";
    if (!extras.empty()) return "unknown subcommand " + argText(extras.front()) + " " + legal;
    return "a subcommand is required " + legal;
  }
  const std::string suffix = " is required";
  if (what.size() <= suffix.size() || what.compare(what.size() - suffix.size(), suffix.size(), suffix) != 0)
    return what;
  const std::string name = what.substr(0, what.size() - suffix.size());
  const CLI::Option* opt = at.app->get_option_no_throw(name);
  if (opt == nullptr) return "missing " + name + " " + help;
  std::string shown = name;
  if (opt->get_positional())
    for (char& c : shown)
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return "missing " + std::string(opt->get_positional() ? "argument " : "flag ") + shown + " (" +
         opt->get_description() + ")";
}

// "--duration: 1 required FLOAT missing" and the other counts.
std::string mismatchText(const std::string& what, const std::string& help) {
  // CLI11's "quiet was given a disallowed flag override" (disable_flag_override: "--quiet=7").
  const std::size_t override = what.find(" was given a disallowed flag override");
  if (override != std::string::npos)
    return "--" + what.substr(0, override) + ": a flag takes no value " + help;
  const std::size_t colon = what.find(": ");
  if (colon == std::string::npos) return what + " " + help;
  const std::string name = what.substr(0, colon);
  if (what.find(" required ") != std::string::npos && what.find(" missing") != std::string::npos)
    return name + ": needs a value " + help;
  return name + ": wrong number of values " + help;
}

// "Could not convert: --version = abc".
std::string conversionText(const Reached& at, const std::string& what, const std::string& help) {
  const std::string lead = "Could not convert: ";
  const std::size_t eq = what.find(" = ");
  if (what.rfind(lead, 0) != 0 || eq == std::string::npos) return what + " " + help;
  const std::string name = what.substr(lead.size(), eq - lead.size());
  const CLI::Option* opt = at.app->get_option_no_throw(name);
  const std::string type = opt != nullptr ? opt->get_type_name() : "";
  const std::string expected = type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0 ? "a whole number"
                               : type.rfind("FLOAT", 0) == 0                           ? "a number"
                                                                                       : "a valid value";
  return name + ": " + argText(what.substr(eq + 3)) + " is not " + expected + " " + help;
}

// A positional argument's check names it in capitals, as the usage line does ("NAME: 'frob' is ...").
std::string validationText(const Reached& at, const std::string& what) {
  const std::size_t colon = what.find(": ");
  if (colon == std::string::npos) return what;
  const CLI::Option* opt = at.app->get_option_no_throw(what.substr(0, colon));
  if (opt == nullptr || !opt->get_positional()) return what;
  std::string name = what.substr(0, colon);
  for (char& c : name)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name + what.substr(colon);
}

std::string parseErrorText(const CLI::App& root, const CLI::ParseError& e) {
  const Reached at = reached(root);
  const std::string help = "(see splkit" + (at.path.empty() ? "" : " " + at.path) + " --help)";
  const std::string what = e.what();
  if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) return requiredText(at, what, help);
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    const std::vector<std::string> extras = root.remaining(true);
    if (extras.empty()) return what + " " + help;
    const std::string more = extras.size() > 1 ? " and " + std::to_string(extras.size() - 1) + " more" : "";
    return (isFlag(extras.front()) ? "unknown flag " : "unexpected argument ") + argText(extras.front()) +
           more + " " + help;
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr) return mismatchText(what, help);
  if (dynamic_cast<const CLI::ConversionError*>(&e) != nullptr) return conversionText(at, what, help);
  if (dynamic_cast<const CLI::ValidationError*>(&e) != nullptr) return validationText(at, what);
  return what;  // the rest already start with the flag's name
}

std::string prefix(const std::string& command) {
  return "splkit" + (command.empty() ? "" : " " + command) + ": ";
}

std::string typeName(const std::type_info& type) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status),
                                              std::free);
  return status == 0 && name ? name.get() : type.name();
}

// The standard library's own texts ("map::at", "vector::_M_default_append", "stoi") are one word.
bool isLibraryText(const std::string& what) {
  return what.empty() || what.find(' ') == std::string::npos || what.rfind("basic_string", 0) == 0;
}

}  // namespace

int reportRunFailure(const std::string& command, const std::exception_ptr& failure, std::ostream& err) {
  const std::string head = prefix(command);
  const std::string internal = head + "internal error (please report it): ";
  try {
    std::rethrow_exception(failure);
  } catch (const CommandLineError& e) {
    err << head << e.what() << "\n";
    return kBadCommandLine;
  } catch (const std::bad_alloc&) {
    err << head << "out of memory while running splkit " << command
        << " (an input too large for this machine? docs/limits.md lists what splkit reads)\n";
  } catch (const std::filesystem::filesystem_error& e) {
    err << head << e.what() << "\n";  // names the operation and the paths
  } catch (const std::system_error& e) {
    // A thread or a lock the system would not give (out of threads or memory): the bare "Resource
    // temporarily unavailable" would not say what was refused.
    err << head << "the system refused a thread or a resource while running splkit " << command << ": "
        << e.code().message() << "\n";
  } catch (const cv::Exception& e) {
    err << internal << "OpenCV failed in " << (e.func.empty() ? "a function" : e.func) << "\n";
  } catch (const YAML::Exception& e) {
    err << internal << "yaml-cpp: " << e.msg << "\n";
  } catch (const nlohmann::json::exception& e) {
    err << internal << "JSON (" << e.id << ")\n";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (isLibraryText(what)) {
      err << internal << typeName(typeid(e)) << " (" << what << ")\n";
    } else {
      err << head << what << "\n";
    }
  } catch (...) {
    err << internal << "an exception of unknown type\n";
  }
  return kBadInput;
}

namespace {

// The program's flags and subcommands; `commands[i]` is chosen when `chosen[i]` was parsed.
struct Program {
  CLI::App app{"splkit: a robot program framework for RoboCup SPL teams, with a simulated NAO"};
  GlobalOptions globals;
  std::string logLevel;
  std::vector<std::unique_ptr<Command>> commands;
  std::vector<CLI::App*> chosen;

  explicit Program(const std::string& version) {
    // "--quiet=7" is no way to say yes: a flag takes no value but "true" (subcommands inherit this).
    app.option_defaults()->disable_flag_override();
    app.set_version_flag("--version", "splkit " + version);
    app.require_subcommand(1);
    app.add_option("--config", globals.configDir,
                   "Configuration folder (default: found beside the executable)");
    app.add_option("--log-level", logLevel,
                   "trace, debug, info, warn, error, critical or off (default: $SPLKIT_LOG_LEVEL or info)");
    commands.push_back(simCommand());
    commands.push_back(scenariosCommand());
    commands.push_back(modulesCommand());
    commands.push_back(benchCommand());
    commands.push_back(visionCommand());
    commands.push_back(renderCommand());
    commands.push_back(gcCommand());
    commands.push_back(ahpCommand());
    commands.push_back(trainBallCommand());
    for (auto& c : commands)
      chosen.push_back(c->add(app));
  }
};

}  // namespace

int runCommandLine(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                   const std::string& version) {
  Program p(version);
  try {
    p.app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return p.app.exit(e, out, err);
    err << prefix(reached(p.app).path) << parseErrorText(p.app, e) << "\n";
    return kBadCommandLine;
  } catch (...) {  // a check that ran out of memory, say
    return reportRunFailure(reached(p.app).path, std::current_exception(), err);
  }
  const std::string command = reached(p.app).path;
  if (p.app.count("--log-level") > 0) {  // an empty level given on purpose is an error too
    spdlog::level::level_enum level;
    if (!parseLogLevel(p.logLevel, level)) {
      err << prefix(command) << "--log-level: " << argText(p.logLevel)
          << " is not a level (trace, debug, info, warn, error, critical or off)\n";
      return kBadCommandLine;
    }
    setLogLevel(level);
  }
  try {
    for (std::size_t i = 0; i < p.commands.size(); ++i)
      if (*p.chosen[i]) return p.commands[i]->run(p.globals);
  } catch (...) {
    return reportRunFailure(command, std::current_exception(), err);
  }
  return 0;
}

}  // namespace splkit
