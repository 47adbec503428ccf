#pragma once

// Checks for numeric command-line flags. CLI11's own Range prints its bounds in full (309 digits for a
// double's maximum) and lets "nan" and "-1" (for an unsigned flag, which then wraps) through; these parse
// the text themselves, refuse anything but a finite number or a whole number in range, and print the
// bounds readably. CLI11 puts the flag's name in front of the message.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace splkit {

// A finite decimal number within [lo, hi]; `unit` is printed after the bounds ("s", "rad").
CLI::Validator finiteWithin(double lo, double hi, const std::string& unit = "");

// A whole decimal number within [lo, hi], with no sign for an unsigned range (lo >= 0).
CLI::Validator wholeWithin(std::int64_t lo, std::int64_t hi);

// A whole decimal number 0..2^64-1 (seeds): no sign, no exponent, no wrap-around.
CLI::Validator unsignedWhole();

}  // namespace splkit
