#include "framework/BoundedFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <cstring>

namespace splkit {

namespace {

std::string fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  if (S_ISFIFO(mode)) return "is a pipe, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

std::string openFailure(int error) {
  switch (error) {
    case ENOENT:
      return "no such file";
    case ENOTDIR:
      return "no such file (a part of the path is not a folder)";
    case EACCES:
      return "permission denied";
    case ELOOP:
      return "too many levels of symbolic links";
    case ENAMETOOLONG:
      return "the path is too long";
    default:
      return std::string("cannot open: ") + std::strerror(error);
  }
}

// A descriptor closed on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string formatBytes(std::size_t bytes) {
  constexpr double kKiB = 1024.0;
  const double b = static_cast<double>(bytes);
  if (bytes < 1024) return fmt::format("{} bytes", bytes);
  if (b < kKiB * kKiB) return fmt::format("{:.4g} KiB", b / kKiB);
  if (b < kKiB * kKiB * kKiB) return fmt::format("{:.4g} MiB", b / (kKiB * kKiB));
  return fmt::format("{:.4g} GiB", b / (kKiB * kKiB * kKiB));
}

std::string unreadableReason(const std::string& path) {
  if (path.empty()) return "an empty path";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return openFailure(errno);
  if (!S_ISREG(st.st_mode)) return fileKind(st.st_mode);
  if (::access(path.c_str(), R_OK) != 0) return openFailure(errno);
  return "";
}

std::string readBoundedFile(const std::string& path, std::size_t limitBytes, std::string_view what) {
  const std::string shown = path.empty() ? std::string("''") : path;
  if (const std::string reason = unreadableReason(path); !reason.empty()) {
    throw InputFileError(shown + ": " + reason);
  }
  // O_NONBLOCK: should the path have become a pipe since stat(), open() must not wait for a writer.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) throw InputFileError(shown + ": " + openFailure(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    throw InputFileError(shown + ": " + fileKind(st.st_mode));
  }
  auto tooLarge = [&](std::size_t size) {
    std::string got = formatBytes(size), limit = formatBytes(limitBytes);
    if (got == limit) got = fmt::format("{} bytes", size), limit = fmt::format("{}-byte", limitBytes);
    return InputFileError(
        fmt::format("{}: {} is over the {} limit for {} (docs/limits.md)", shown, got, limit, what));
  };
  if (static_cast<std::size_t>(st.st_size) > limitBytes) throw tooLarge(static_cast<std::size_t>(st.st_size));
  // The size can change while we read (a file still being written): never read past the limit.
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == bytes.size()) {
      if (bytes.size() > limitBytes) throw tooLarge(bytes.size());
      bytes.resize(bytes.size() + 4096);
    }
    const ssize_t n = ::read(file.fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputFileError(shown + ": read failed: " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  if (got > limitBytes) throw tooLarge(got);
  return bytes;
}

}  // namespace splkit
