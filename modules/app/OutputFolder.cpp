#include "modules/app/OutputFolder.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "framework/BoundedFile.h"
#include "framework/InputLimits.h"
#include "modules/app/CliChecks.h"
#include "modules/app/OutputFile.h"

namespace splkit {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSummary = "summary.json";
// The pictures a summary from before "files" can have written (AllocationReport::writePictures).
constexpr const char* kLegacyPictures[] = {"allocation_progress.png", "allocation_subsumption.png",
                                           "allocation_fitness.png"};

bool validUtf8(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

void addName(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

// The first existing folder at or above `p` (where create_directories would start), and the folder just
// below it that creating `p` would make ("" when `p` exists).
fs::path firstMissing(const fs::path& p, fs::path& existing) {
  fs::path missing;
  existing = p;
  std::error_code ec;
  while (!existing.empty() && !fs::exists(fs::symlink_status(existing, ec))) {
    missing = existing;
    existing = existing.parent_path();
  }
  if (existing.empty()) existing = ".";
  return missing;
}

}  // namespace

bool isPlainFileName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

std::string outputFileProblem(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a folder; cannot write a file there";
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const fs::file_status st = fs::status(parent, ec);
  if (!fs::exists(st)) return "no folder " + parent.string() + " to write it in";
  if (!fs::is_directory(st)) return parent.string() + " is not a folder";
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    return "cannot write in " + parent.string() + ": " + std::strerror(errno);
  return "";
}

std::vector<std::string> earlierRunFiles(const nlohmann::json& earlier) {
  std::vector<std::string> names;
  if (earlier.is_object() && earlier.contains("files") && earlier["files"].is_array()) {
    for (const auto& f : earlier["files"])
      if (f.is_string() && isPlainFileName(f.get<std::string>())) addName(names, f.get<std::string>());
  } else if (earlier.is_object() && earlier.contains("pictures") && earlier["pictures"].is_array()) {
    for (const auto& p : earlier["pictures"]) {
      if (!p.is_string()) continue;
      const std::string name = fs::path(p.get<std::string>()).filename().string();
      for (const char* known : kLegacyPictures)
        if (name == known) addName(names, name);
    }
  }
  addName(names, kSummary);
  return names;
}

std::string firstInvalidUtf8(const nlohmann::json& j) {
  if (j.is_string()) return validUtf8(j.get_ref<const std::string&>()) ? "" : "/";
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (std::string at = firstInvalidUtf8(j[i]); !at.empty())
        return "/" + std::to_string(i) + (at == "/" ? "" : at);
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (!validUtf8(key)) return "/(a key)";
      if (std::string at = firstInvalidUtf8(value); !at.empty()) return "/" + key + (at == "/" ? "" : at);
    }
  }
  return "";
}

OutputFolder::OutputFolder(fs::path dir) : dir_(std::move(dir)) {
  const std::string place = "--out " + dir_.string() + ": ";
  std::error_code ec;
  const fs::file_status st = fs::status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(st)) throw CommandLineError(place + "exists and is not a folder");
  fs::path existing;
  created_ = firstMissing(dir_, existing);
  if (!fs::is_directory(existing, ec))
    throw CommandLineError(place + "cannot create it: " + existing.string() + " is not a folder");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error(place + "cannot write in " + existing.string() + ": " + std::strerror(errno));
  const fs::path summary = dir_ / kSummary;
  if (fs::exists(fs::symlink_status(summary, ec))) {
    const std::string text = readBoundedFile(summary.string(), limits::kRunSummaryBytes, "a run's summary");
    const nlohmann::json earlier = nlohmann::json::parse(text, nullptr, false);
    if (earlier.is_object() && earlier.contains("log_digest")) {
      earlier_ = earlierRunFiles(earlier);
    } else {
      earlier_ = {kSummary};
      warning_ = place + "the summary.json there is not a splkit run's; it is replaced, nothing else removed";
    }
  }
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(place + "cannot create it: " + ec.message());
  std::string templ = (dir_ / ".splkit-run-XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr)
    throw std::runtime_error(place + "cannot write in it: " + std::strerror(errno));
  staging_ = templ;
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  if (committed_ || created_.empty()) return;
  // Remove the folders this made, innermost first, as long as they are empty.
  for (fs::path p = dir_; !p.empty(); p = p.parent_path()) {
    if (!fs::is_empty(p, ec) || !fs::remove(p, ec)) break;
    if (p == created_) break;
  }
}

std::size_t OutputFolder::commit(nlohmann::json& summary) {
  const std::string place = "--out " + dir_.string() + ": ";
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(staging_, ec))
    files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  if (summary.contains("pictures"))
    for (auto& p : summary["pictures"])
      p = (dir_ / fs::path(p.get<std::string>()).filename()).string();
  files.push_back(kSummary);
  summary["files"] = files;
  if (const std::string at = firstInvalidUtf8(summary); !at.empty())
    throw OutputFileError(place + "summary.json not written: the summary's " + at +
                          " is not valid UTF-8 (JSON needs UTF-8 text)");
  std::size_t replaced = 0;
  for (const std::string& name : earlier_) {
    const fs::path p = dir_ / name;
    const fs::file_status st = fs::symlink_status(p, ec);
    if (!fs::is_regular_file(st) && !fs::is_symlink(st)) continue;
    ++replaced;
    // Files the new run writes are replaced by rename, atomically; only the others are removed.
    if (std::find(files.begin(), files.end(), name) != files.end()) continue;
    if (!fs::remove(p, ec) && ec)
      throw OutputFileError(place + "cannot remove the earlier run's " + name + ": " + ec.message());
  }
  for (const std::string& name : files) {
    if (name == kSummary) continue;
    fs::rename(staging_ / name, dir_ / name, ec);
    if (ec) throw OutputFileError(place + "cannot move " + name + " in: " + ec.message());
  }
  writeJsonFile((dir_ / kSummary).string(), summary);
  committed_ = true;
  fs::remove_all(staging_, ec);
  staging_.clear();
  return replaced;
}

}  // namespace splkit
