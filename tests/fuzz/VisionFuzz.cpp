// Any bytes as a camera image through the whole vision pipeline: the first bytes choose the camera and
// the head's yaw and pitch, the rest are the YUYV pixels of a 160x120 frame (repeated when the input is
// shorter). Vision must answer with percepts, never crash or read outside the image, and every number it
// reports must be finite, with confidences in [0, 1] and the boundary within the image. Each input is
// seen twice in a row so that the ball tracker runs on it as well.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <type_traits>
#include <vector>

#include "perception/vision/CameraMounts.h"
#include "perception/vision/VisionPipeline.h"

namespace {

using namespace splkit::vision;

constexpr int kWidth = 160, kHeight = 120;

void check(bool ok) {
  if (!ok) std::abort();
}

// Walks a percept's fields (visit()) and checks each number.
struct FiniteCheck {
  template <class T>
  void operator()(const char* name, const T& value) const {
    if constexpr (std::is_floating_point_v<T>) {
      check(std::isfinite(value));
      if (std::string_view(name) == "confidence") check(value >= 0 && value <= 1);
    } else if constexpr (requires { value.allFinite(); }) {
      check(value.allFinite());
    } else if constexpr (requires { value.begin(); }) {
      for (const auto& element : value)
        (*this)(name, element);
    } else if constexpr (requires { value.visit(*this); }) {
      value.visit(*this);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const Camera camera = data[0] & 1 ? Camera::Bottom : Camera::Top;
  const double yaw = (data[1] / 255.0 - 0.5) * 4.0;    // beyond the joint limits too
  const double pitch = (data[2] / 255.0 - 0.5) * 1.6;  // -0.8 .. 0.8 rad
  data += 3, size -= 3;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(kWidth) * kHeight * 2, 0);
  if (size > 0)
    for (std::size_t i = 0; i < pixels.size(); ++i)
      pixels[i] = data[i % size];
  const CameraModel model = standingCamera(camera, kWidth, kHeight, yaw, pitch);
  VisionPipeline pipeline;
  for (int frame = 0; frame < 2; ++frame) {
    const CameraPercepts p = pipeline.process(YuyvView(pixels.data(), kWidth, kHeight), model);
    check(p.width == kWidth && p.height == kHeight);
    p.visit(FiniteCheck{});
    for (const auto& point : p.fieldBoundary.points)
      check(point.x() >= 0 && point.x() <= kWidth && point.y() >= 0 && point.y() <= kHeight);
  }
  return 0;
}
