#include "modules/app/Paths.h"

#include "modules/app/CliChecks.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace splkit {

namespace fs = std::filesystem;

namespace {

// What a configuration folder must hold for every subcommand: the threads and the modules' parameters
// (every run loads both), and the folders the robot models and the scenarios are found in.
constexpr const char* kConfigFiles[] = {"threads.yaml", "modules.yaml"};
constexpr const char* kConfigFolders[] = {"robots", "scenarios"};

bool isConfigDir(const fs::path& p) {
  return configDirProblem(p).empty();
}

}  // namespace

std::string configDirProblem(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return "no such folder";
  if (!fs::is_directory(st)) return "not a folder";
  std::string missing;
  for (const char* f : kConfigFiles)
    if (!fs::is_regular_file(dir / f, ec)) missing += (missing.empty() ? "" : ", ") + std::string(f);
  for (const char* f : kConfigFolders)
    if (!fs::is_directory(dir / f, ec)) missing += (missing.empty() ? "" : ", ") + std::string(f) + "/";
  if (missing.empty()) return "";
  return "not a configuration folder (no " + missing + ")";
}

fs::path findConfigDir(const std::string& explicitDir) {
  if (!explicitDir.empty()) {
    if (const std::string problem = configDirProblem(explicitDir); !problem.empty())
      throw CommandLineError("--config " + explicitDir + ": " + problem);
    return explicitDir;
  }
  if (const char* env = std::getenv("SPLKIT_CONFIG_DIR"); env != nullptr && env[0] != '\0') {
    if (const std::string problem = configDirProblem(env); !problem.empty())
      throw std::runtime_error(std::string("SPLKIT_CONFIG_DIR=") + env + ": " + problem);
    return env;
  }
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::string tried;
  if (!ec) {
    fs::path dir = exe.parent_path();
    for (int up = 0; up <= 4 && !dir.empty(); ++up) {
      if (isConfigDir(dir / "config")) return dir / "config";
      tried += (tried.empty() ? "" : ", ") + (dir / "config").string();
      dir = dir.parent_path();
    }
  }
  if (isConfigDir("config")) return "config";
  throw std::runtime_error("no configuration folder found (tried " + tried +
                           ", ./config); pass --config DIR or set SPLKIT_CONFIG_DIR");
}

}  // namespace splkit
