#pragma once

// The splkit command line: parses the arguments, runs the chosen subcommand, and turns every failure into
// one line on the error stream and an exit status (docs/program.md, "Exit status"):
//   0  success, and --help / --version;
//   1  bad input or a failed run ("splkit sim: <place>: <what was wrong>");
//   2  a bad command line ("splkit sim: unknown flag '--frob' (see splkit sim --help)").
// CLI11's own exit codes (105-115) and its generic texts never reach the user.

#include <exception>
#include <iosfwd>
#include <string>

namespace splkit {

// argv[0] is the program's name. `out` takes --help and --version ("splkit <version>"); the subcommands
// print to stdout.
int runCommandLine(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                   const std::string& version = "0.0.0");

// The line for an exception that escaped a subcommand's run; returns the exit status (1). `command` is
// the subcommand's path ("sim", "gc decode"; "" for none). splkit's own errors print as they are;
// running out of memory and foreign exceptions (the standard library's, OpenCV's, yaml-cpp's,
// nlohmann::json's) never print their raw text.
int reportRunFailure(const std::string& command, const std::exception_ptr& failure, std::ostream& err);

}  // namespace splkit
