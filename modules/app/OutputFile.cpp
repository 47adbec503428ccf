#include "modules/app/OutputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace splkit {

namespace {

std::string errnoText(int error) {
  return std::strerror(error);
}

// Writes all of `bytes` to `fd`; "" on success, else why not.
std::string writeAll(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errnoText(errno);
    done += static_cast<std::size_t>(n);
  }
  return "";
}

void writeInPlace(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_TRUNC);
  if (fd < 0) throw OutputFileError(path + ": cannot write: " + errnoText(errno));
  std::string failure = writeAll(fd, bytes);
  if (::close(fd) != 0 && failure.empty()) failure = errnoText(errno);
  if (!failure.empty()) throw OutputFileError(path + ": write failed: " + failure);
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputFileError(path + ": is a folder; cannot write a file there");
    if (!S_ISREG(st.st_mode)) return writeInPlace(path, bytes);
  }
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  std::string temporary = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) throw OutputFileError(path + ": cannot write: " + errnoText(errno));
  std::string failure = writeAll(fd, bytes);
  if (failure.empty() && ::fchmod(fd, 0644) != 0) failure = errnoText(errno);
  if (::close(fd) != 0 && failure.empty()) failure = errnoText(errno);
  if (failure.empty() && ::rename(temporary.c_str(), path.c_str()) != 0) failure = errnoText(errno);
  if (!failure.empty()) {
    ::unlink(temporary.c_str());
    throw OutputFileError(path + ": write failed: " + failure);
  }
}

void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  std::string text;
  try {
    text = j.dump(2) + "\n";
  } catch (const nlohmann::json::exception&) {
    throw OutputFileError(path + ": not written: the output holds text that is not valid UTF-8");
  }
  writeFileAtomically(path, text);
}

void writeImageFile(const std::string& path, const cv::Mat& image, const std::vector<int>& params) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty()) throw OutputFileError(path + ": no extension to choose an image format by (.png, .jpg)");
  std::vector<unsigned char> encoded;
  bool ok = false;
  try {
    ok = cv::imencode(ext, image, encoded, params);
  } catch (const cv::Exception&) {
    ok = false;  // OpenCV's own text names its source files; ours names the user's file
  }
  if (!ok) throw OutputFileError(path + ": cannot encode an image as '" + ext + "' (.png or .jpg expected)");
  writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

}  // namespace splkit
