#pragma once

// One bad input for the splkit program and what it must do with it. The cases are generated (cases/*.cpp),
// never stored: each writes its files into a scratch folder when it runs.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace splkit::badinput {

enum class Expect {
  Refused,   // a non-zero exit with a clear message on stderr
  Warned,    // legal but unusual: exit 0 and a warning on stderr
  Accepted,  // legal: exit 0, and what it must say (`mentions`) on stdout or stderr
};

struct BadInput {
  std::string name;   // class_detail, a GoogleTest name (letters, digits, '_')
  std::string klass;  // the class of input: files, numbers, scenario, model, ahp, gc, image, output, cli
  // The command line after the program's name; "{dir}" is the scratch folder, "{config}" the source
  // tree's config/. Unless `ownConfig`, "--config {config}" goes in front.
  std::vector<std::string> args;
  bool ownConfig = false;
  // Files written into the scratch folder before the run (name relative to it, then the bytes).
  std::vector<std::pair<std::string, std::string>> files;
  // Anything else to set up (a pipe, a link, a sparse file); gets the scratch folder.
  std::function<void(const std::string& dir)> prepare;
  Expect expect = Expect::Refused;
  // stderr must contain each (after "{dir}"/"{config}" substitution), case-sensitively.
  std::vector<std::string> mentions;
  // Paths (relative to the scratch folder) that must not exist afterwards: no partial output.
  std::vector<std::string> absent;
  // Paths that must exist afterwards (what a run must not delete, or must write).
  std::vector<std::string> present;
};

using Cases = std::vector<BadInput>;

// GoogleTest shows a case by its name (not as bytes).
inline void PrintTo(const BadInput& c, std::ostream* os) {
  *os << c.name;
}

// The generators, one per class (cases/).
Cases fileCases();
Cases flagCases();
Cases commandLineCases();
Cases scenarioCases();
Cases modelCases();
Cases ahpCases();
Cases gcCases();
Cases imageCases();
Cases annotationCases();
Cases outputCases();
Cases controlCases();

// Every case, in a fixed order.
const Cases& allCases();

// A scenario file's text: a plain one-robot stand scenario with `extra` lines appended at the top level
// (or replacing the teams section when `teams` is given).
std::string scenarioText(const std::string& extra, const std::string& teams = "");

}  // namespace splkit::badinput
