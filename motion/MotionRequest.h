#pragma once

#include <string>

namespace splkit::motion {

// What behaviour asks of motion. For now a named key pose (stand, sit, ...); walk and kick requests join
// when the walk and kick engines arrive.
struct MotionRequest {
  std::string pose;
  double duration = 0.0;  // s, at least; motion lengthens it to respect joint speed limits

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("duration", duration);
  }
};

struct MotionStatus {
  std::string pose;         // the pose being played or held
  float progress = 0.0f;    // 0..1
  bool safeStance = false;  // overriding requests because the watchdog tripped

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("progress", progress), v("safeStance", safeStance);
  }
};

}  // namespace splkit::motion
