#pragma once

#include <filesystem>
#include <string>

namespace splkit {

// Finds the configuration folder: --config, else $SPLKIT_CONFIG_DIR, else a config/ folder holding
// threads.yaml beside the executable or up to four folders above it (build trees, robot bundles), else
// ./config. Throws std::runtime_error naming where it looked, or what an explicit folder lacks.
std::filesystem::path findConfigDir(const std::string& explicitDir);

// Why `dir` is not a configuration folder ("no such folder", "not a folder", "not a configuration folder:
// no modules.yaml, scenarios/ (...)"), or "" when it is one.
std::string configDirProblem(const std::filesystem::path& dir);

}  // namespace splkit
