#pragma once

#include <filesystem>
#include <string>

namespace splkit {

// Finds the configuration folder: --config, else $SPLKIT_CONFIG_DIR, else a config/ folder holding
// threads.yaml beside the executable or up to four folders above it (build trees, robot bundles), else
// ./config. Throws std::runtime_error naming where it looked.
std::filesystem::path findConfigDir(const std::string& explicitDir);

}  // namespace splkit
