// The scenario's pictures: section (pictures: {localisation: [robots]}) and its errors at file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "framework/Config.h"
#include "modules/app/Scenario.h"

namespace splkit {
namespace {

Scenario picturesScenario(const std::string& name, const std::string& pictures) {
  const auto path = std::filesystem::path(testing::TempDir()) / (name + ".yaml");
  std::ofstream(path, std::ios::binary)
      << "teams:\n  - {number: 5, robots: [{player: 1, at: [-1, 0, 0]}, {player: 2, at: [-2, 0, 0]}]}\n"
      << "pictures: " << pictures << "\n";
  return loadScenario(SPLKIT_CONFIG_DIR, path.string());
}

std::string picturesError(const std::string& name, const std::string& pictures) {
  try {
    picturesScenario(name, pictures);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioPictures, LocalisationListsRobotsFromOne) {
  EXPECT_EQ(picturesScenario("pictures_two", "{localisation: [2, 1]}").localisationPictures,
            (std::vector<int>{1, 0}));
  EXPECT_TRUE(picturesScenario("pictures_none", "{}").localisationPictures.empty());
}

TEST(ScenarioPictures, ABadEntryIsReportedAtItsFileAndLine) {
  const std::string missing = picturesError("pictures_missing", "{localisation: [3]}");
  EXPECT_NE(missing.find("pictures_missing.yaml:3"), std::string::npos) << missing;
  EXPECT_NE(missing.find("robot 3 does not exist"), std::string::npos) << missing;
  const std::string twice = picturesError("pictures_twice", "{localisation: [1, 1]}");
  EXPECT_NE(twice.find("listed twice"), std::string::npos) << twice;
  const std::string word = picturesError("pictures_word", "{localisation: [one]}");
  EXPECT_NE(word.find("pictures_word.yaml:3"), std::string::npos) << word;
  const std::string key = picturesError("pictures_key", "{allocation: [1]}");
  EXPECT_NE(key.find("allocation"), std::string::npos) << key;
  const std::string notList = picturesError("pictures_scalar", "{localisation: 1}");
  EXPECT_NE(notList.find("lists robots"), std::string::npos) << notList;
}

}  // namespace
}  // namespace splkit
