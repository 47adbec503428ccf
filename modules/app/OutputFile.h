#pragma once

// Every file splkit writes goes through here, so output is all or nothing: the bytes go to a temporary
// file beside the target and are renamed over it only once every write and the close succeeded. A failed
// run or a full disk never leaves a cut-short or empty file behind, and a failed write is always an error.
// A target that exists and is not a regular file (/dev/stdout, /dev/full, a pipe) is written in place,
// with the same error checks, since renaming over it would replace the device.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace splkit {

// what() is "<path>: <reason>".
class OutputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void writeFileAtomically(const std::string& path, std::string_view bytes);

// Indented JSON. Text that is not valid UTF-8 (a scenario name, say) is an error before anything is
// written.
void writeJsonFile(const std::string& path, const nlohmann::json& j);

// Encodes by the path's extension (.png, .jpg, ...) with OpenCV's `params`, then writes atomically.
void writeImageFile(const std::string& path, const cv::Mat& image, const std::vector<int>& params = {});

}  // namespace splkit
