#include "modules/app/CliChecks.h"

#include <gtest/gtest.h>

#include <string>

namespace splkit {
namespace {

// What the check says of `text` ("" when it passes), as CLI11 would ask it.
std::string checkText(const CLI::Validator& v, std::string text) {
  return v(text);
}

TEST(CliChecks, FiniteWithinRefusesNonFiniteAndOutOfRangeWithReadableBounds) {
  const CLI::Validator v = finiteWithin(0.001, 604800.0, "s");
  EXPECT_EQ(checkText(v, "10"), "");
  EXPECT_EQ(checkText(v, "0.001"), "");
  EXPECT_EQ(checkText(v, "1e12"), "1e+12 is out of range 0.001..604800 s");
  EXPECT_EQ(checkText(v, "1e308"), "1e+308 is out of range 0.001..604800 s");
  EXPECT_EQ(checkText(v, "nan"), "'nan' is not a finite number");
  EXPECT_EQ(checkText(v, "inf"), "'inf' is not a finite number");
  EXPECT_EQ(checkText(v, "-3"), "-3 is out of range 0.001..604800 s");
  EXPECT_EQ(checkText(v, "5s"), "'5s' is not a finite number");
  EXPECT_EQ(checkText(v, ""), "'' is not a finite number");
}

TEST(CliChecks, WholeWithinRefusesFractionsWordsAndOutOfRange) {
  const CLI::Validator v = wholeWithin(1, 64);
  EXPECT_EQ(checkText(v, "1"), "");
  EXPECT_EQ(checkText(v, "64"), "");
  EXPECT_EQ(checkText(v, "65"), "65 is out of range 1..64");
  EXPECT_EQ(checkText(v, "0"), "0 is out of range 1..64");
  EXPECT_EQ(checkText(v, "2.5"), "'2.5' is not a whole number (1..64)");
  EXPECT_EQ(checkText(v, "x"), "'x' is not a whole number (1..64)");
  EXPECT_EQ(checkText(v, "99999999999999999999"), "'99999999999999999999' is not a whole number (1..64)");
}

TEST(CliChecks, UnsignedWholeRefusesNegativeInsteadOfWrapping) {
  const CLI::Validator v = unsignedWhole();
  EXPECT_EQ(checkText(v, "0"), "");
  EXPECT_EQ(checkText(v, "18446744073709551615"), "");
  EXPECT_EQ(checkText(v, "-1"), "'-1' is negative (0..2^64-1)");
  EXPECT_EQ(checkText(v, "18446744073709551616"), "'18446744073709551616' is not a whole number 0..2^64-1");
  EXPECT_EQ(checkText(v, "1e3"), "'1e3' is not a whole number 0..2^64-1");
}

TEST(CliChecks, LongTextIsCutInTheMessage) {
  const std::string text(500, '7');
  const std::string message = checkText(wholeWithin(1, 64), text + "x");
  EXPECT_LT(message.size(), 80u) << message;
  EXPECT_NE(message.find("..."), std::string::npos);
}

TEST(CliChecks, OneOfListsTheLegalValues) {
  const CLI::Validator v = oneOf({"dynamic", "kinematic"});
  EXPECT_EQ(checkText(v, "dynamic"), "");
  EXPECT_EQ(checkText(v, "Dynamic"), "'Dynamic' is not one of dynamic, kinematic");
  EXPECT_EQ(checkText(v, ""), "'' is not one of dynamic, kinematic");
}

TEST(CliChecks, NonEmptyPath) {
  EXPECT_EQ(checkText(nonEmptyPath(), "out"), "");
  EXPECT_EQ(checkText(nonEmptyPath(), ""), "an empty path");
}

TEST(CliChecks, ListOf) {
  EXPECT_EQ(listOf({}), "");
  EXPECT_EQ(listOf({"a"}), "a");
  EXPECT_EQ(listOf({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(listOf({"a", "b", "c"}, " or "), "a, b or c");
}

TEST(CliChecks, ThreadsWarningOnlyBeyondTheCores) {
  EXPECT_EQ(threadsWarning("--physics-threads", 2, 2), "");
  EXPECT_EQ(threadsWarning("--physics-threads", 1, 1), "");
  EXPECT_EQ(threadsWarning("--physics-threads", 64, 0), "");  // core count unknown
  EXPECT_EQ(threadsWarning("--physics-threads", 64, 2),
            "--physics-threads 64 on a 2-core machine: more threads than cores only slows the step (the "
            "results do not change)");
}

}  // namespace
}  // namespace splkit
