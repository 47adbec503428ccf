#include "modules/app/Paths.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace splkit {

namespace fs = std::filesystem;

namespace {
bool isConfigDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p / "threads.yaml", ec);
}
}  // namespace

fs::path findConfigDir(const std::string& explicitDir) {
  if (!explicitDir.empty()) {
    if (!isConfigDir(explicitDir))
      throw std::runtime_error(explicitDir + ": not a configuration folder (no threads.yaml)");
    return explicitDir;
  }
  if (const char* env = std::getenv("SPLKIT_CONFIG_DIR"); env != nullptr && env[0] != '\0') {
    if (!isConfigDir(env))
      throw std::runtime_error(std::string("SPLKIT_CONFIG_DIR=") + env + ": no threads.yaml there");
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
