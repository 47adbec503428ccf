#pragma once

// What the case generators share: building cases, writing special files, GoogleTest-safe names.

#include <string>
#include <vector>

#include "tests/bad_input/BadInput.h"

namespace splkit::badinput {

// A refused case: `args` after the program's name, `mentions` what stderr must name.
BadInput refused(std::string name, std::string klass, std::vector<std::string> args,
                 std::vector<std::string> mentions);

// A letters-digits-underscore version of `text` for a test name ("1e308" -> "1e308", "-1" -> "minus1").
std::string nameSafe(const std::string& text);

// Every case's scratch folder holds this valid camera image (640x480 colour PNG), for cases whose bad
// input is something else (a flag, an output path).
inline constexpr const char* kCameraImage = "camera.png";
std::string cameraPng();

// The source tree's tests/data/ (fixtures: GameController packets, images).
std::string dataDir();

// Special files, made when a case runs.
void makeFifo(const std::string& path);
void makeSymlink(const std::string& target, const std::string& path);
void makeFolder(const std::string& path);
void makeSparseFile(const std::string& path, std::size_t bytes);
void writeBytes(const std::string& path, const std::string& bytes);
std::string readBytes(const std::string& path);

// Deterministic pseudo-random bytes (a fixed generator: the same on every machine).
std::string randomBytes(std::size_t count, unsigned seed);

// `sim --scenario {dir}/s.yaml --duration 0.1 --quiet` on a scenario with `text`.
BadInput scenarioCase(std::string name, const std::string& text, std::vector<std::string> mentions);

}  // namespace splkit::badinput
