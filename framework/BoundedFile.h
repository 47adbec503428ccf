#pragma once

// Reading a whole input file with a size limit (InputLimits.h). Only regular files are read: a folder, a
// device (/dev/zero, /dev/null) or a pipe is refused by name before a byte is read, and a file over the
// limit is refused from its size, so no reader ever grows without bound.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace splkit {

// what() is "<path>: <reason>", e.g. "/tmp: is a folder, not a file" or "big.yaml: 30 MB is over the
// 256 KiB limit for a YAML file".
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Why `path` cannot be read as a file, or "" when it can: missing, a folder, not a regular file,
// unreadable.
std::string unreadableReason(const std::string& path);

// The file's bytes; throws InputFileError when unreadableReason() is not empty or the file is larger than
// `limitBytes`. `what` names the kind of input in the message ("a YAML file", "an image").
std::string readBoundedFile(const std::string& path, std::size_t limitBytes, std::string_view what);

// "256 KiB", "64 MiB", "1.5 GB": a byte count as people read it (error messages, docs).
std::string formatBytes(std::size_t bytes);

}  // namespace splkit
