#pragma once

// Checks for numeric command-line flags. CLI11's own Range prints its bounds in full (309 digits for a
// double's maximum) and lets "nan" and "-1" (for an unsigned flag, which then wraps) through; these parse
// the text themselves, refuse anything but a finite number or a whole number in range, and print the
// bounds readably. CLI11 puts the flag's name in front of the message.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit {

// A flag's value found wrong after parsing (a --config folder that is not one, an --out that is a file):
// reported like CLI11's errors, "splkit <command>: <flag> <value>: <reason>", with exit status 2.
class CommandLineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A finite decimal number within [lo, hi]; `unit` is printed after the bounds ("s", "rad").
CLI::Validator finiteWithin(double lo, double hi, const std::string& unit = "");

// A whole decimal number within [lo, hi], with no sign for an unsigned range (lo >= 0).
CLI::Validator wholeWithin(std::int64_t lo, std::int64_t hi);

// A whole decimal number 0..2^64-1 (seeds): no sign, no exponent, no wrap-around.
CLI::Validator unsignedWhole();

// One of `names` (exactly); the message lists them: "'fast' is not one of dynamic, kinematic".
CLI::Validator oneOf(std::vector<std::string> names);

// A file or folder name that is not empty (`--out ""` would otherwise mean "no output" without a word).
CLI::Validator nonEmptyPath();

// "a, b or c": the legal values in a message.
std::string listOf(const std::vector<std::string>& names, const std::string& lastSeparator = ", ");

// The warning for more worker threads than the machine has cores (legal: the results do not change, but
// the step only gets slower), or "" when `threads` fit in `cores` or the core count is unknown (0).
std::string threadsWarning(const std::string& flag, int threads, unsigned cores);

}  // namespace splkit
