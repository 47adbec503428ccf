#include "modules/app/CliChecks.h"

#include <fmt/format.h>
#include <charconv>
#include <cmath>

namespace splkit {

namespace {

std::string flagText(const std::string& text) {
  constexpr std::size_t kShown = 40;
  return "'" + (text.size() > kShown ? text.substr(0, kShown) + "..." : text) + "'";
}

// True when all of `text` is one number of type T (no leading '+', spaces or trailing characters).
template <class T>
bool parsesWhole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

CLI::Validator finiteWithin(double lo, double hi, const std::string& unit) {
  const std::string bounds = fmt::format("{:g}..{:g}{}{}", lo, hi, unit.empty() ? "" : " ", unit);
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        double v = 0.0;
        if (!parsesWhole(text, v) || !std::isfinite(v)) return flagText(text) + " is not a finite number";
        if (v < lo || v > hi) return fmt::format("{:g} is out of range {}", v, bounds);
        return "";
      },
      "in " + bounds);
}

CLI::Validator wholeWithin(std::int64_t lo, std::int64_t hi) {
  const std::string bounds = fmt::format("{}..{}", lo, hi);
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        std::int64_t v = 0;
        if (!parsesWhole(text, v)) return flagText(text) + " is not a whole number (" + bounds + ")";
        if (v < lo || v > hi) return fmt::format("{} is out of range {}", v, bounds);
        return "";
      },
      "in " + bounds);
}

CLI::Validator unsignedWhole() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (!text.empty() && text[0] == '-') return flagText(text) + " is negative (0..2^64-1)";
        if (!parsesWhole(text, v)) return flagText(text) + " is not a whole number 0..2^64-1";
        return "";
      },
      "0..2^64-1");
}

CLI::Validator nonEmptyPath() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "an empty path" : ""; },
                        "");
}

std::string listOf(const std::vector<std::string>& names, const std::string& lastSeparator) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? lastSeparator : ", ") + names[i];
  return text;
}

CLI::Validator oneOf(std::vector<std::string> names) {
  const std::string legal = listOf(names);
  return CLI::Validator(
      [names = std::move(names), legal](std::string& text) -> std::string {
        for (const std::string& n : names)
          if (text == n) return "";
        return flagText(text) + " is not one of " + legal;
      },
      "{" + legal + "}");
}

std::string threadsWarning(const std::string& flag, int threads, unsigned cores) {
  if (cores == 0 || threads <= static_cast<int>(cores)) return "";
  return fmt::format(
      "{} {} on a {}-core machine: more threads than cores only slows the step (the results do not change)",
      flag, threads, cores);
}

}  // namespace splkit
