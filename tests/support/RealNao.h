#pragma once

// Where the real NAO camera images of ../shared/data/real-nao are (COCO boxes in annotations.json). They
// are read where present and never copied into the repository; a test that needs them skips with a
// message when they are absent. SPLKIT_REAL_NAO in the environment overrides the built-in path.

#include <cstdlib>
#include <filesystem>
#include <optional>

namespace splkit::testdata {

inline std::optional<std::filesystem::path> realNaoDir() {
  const char* env = std::getenv("SPLKIT_REAL_NAO");
#ifdef SPLKIT_REAL_NAO_DIR
  const std::filesystem::path dir = env ? env : SPLKIT_REAL_NAO_DIR;
#else
  if (!env) return std::nullopt;
  const std::filesystem::path dir = env;
#endif
  std::error_code ec;
  if (std::filesystem::is_regular_file(dir / "annotations.json", ec)) return dir;
  return std::nullopt;
}

}  // namespace splkit::testdata

// Skips the calling test with a message when the real images are absent.
#define SPLKIT_REQUIRE_REAL_NAO(dirVar)                                                              \
  const auto dirVar##Opt = ::splkit::testdata::realNaoDir();                                         \
  if (!dirVar##Opt) GTEST_SKIP() << "../shared/data/real-nao not found (set SPLKIT_REAL_NAO to it)"; \
  const std::filesystem::path dirVar = *dirVar##Opt
