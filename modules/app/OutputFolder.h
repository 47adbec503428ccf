#pragma once

// Where `splkit sim --out DIR` puts a run's files (summary.json and the scenario's pictures), all or
// nothing. The folder is checked before the run (so a long run never ends in "cannot create folder"); the
// run draws its pictures into a staging folder inside DIR; only once the run succeeded and its summary can
// be written do the files move into DIR. An earlier run's files in DIR (the ones its summary.json lists)
// are removed first, so an old plot never sits beside a new summary; other files in DIR are left alone.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace splkit {

class OutputFolder {
 public:
  // Refuses (std::runtime_error "--out DIR: <reason>") a DIR that exists and is not a folder, cannot be
  // created or written, or whose summary.json cannot be read; creates DIR and the staging folder.
  explicit OutputFolder(std::filesystem::path dir);
  // Without commit(): removes the staging folder, and DIR if this made it and it is empty.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where the run writes its pictures until commit().
  const std::filesystem::path& staging() const { return staging_; }
  // The earlier run's files in DIR (plain names, summary.json included); empty when there was none.
  const std::vector<std::string>& earlierFiles() const { return earlier_; }
  // What the earlier summary.json said that is worth a warning ("" when nothing).
  const std::string& warning() const { return warning_; }

  // After a successful run: points the summary's "pictures" at DIR, lists every file written in "files",
  // checks the summary can be written (valid UTF-8), removes the earlier run's files, moves the pictures
  // in and writes DIR/summary.json. Returns how many of the earlier run's files were replaced.
  std::size_t commit(nlohmann::json& summary);

 private:
  std::filesystem::path dir_, staging_, created_;
  std::vector<std::string> earlier_;
  std::string warning_;
  bool committed_ = false;
};

// Why a file cannot be written at `path` (checked before a long run that ends in writing it: `bench
// --json`): it is a folder, or the folder it goes in is missing, not a folder or not writable; "" when
// it looks writable.
std::string outputFileProblem(const std::filesystem::path& path);

// A name that stays inside the folder it is joined to: not empty, no '/', not "." or "..".
bool isPlainFileName(const std::string& name);

// The files an earlier summary.json says its run wrote: its "files" (plain names only), or, for a summary
// from before "files", the allocation pictures its "pictures" name; summary.json itself always.
std::vector<std::string> earlierRunFiles(const nlohmann::json& earlier);

// The JSON pointer of the first string (or key) in `j` that is not valid UTF-8; "" when all are valid.
std::string firstInvalidUtf8(const nlohmann::json& j);

}  // namespace splkit
