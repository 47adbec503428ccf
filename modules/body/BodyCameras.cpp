#include "modules/body/BodyCameras.h"

#include "modules/body/BodyModules.h"

namespace splkit {

BodyCameras::BodyCameras() : Module(kName, kDescription) {}

void BodyCameras::init() {
  requireBody(*this);
}

void BodyCameras::cycle() {
  Body& body = requireBody(*this);
  for (CameraId id : {CameraId::Top, CameraId::Bottom}) {
    std::optional<CameraFrame> frame = body.camera(id);
    const auto c = static_cast<std::size_t>(id);
    // A frame already written is not written again: its key's sequence moves once per frame taken.
    if (!frame || (written_[c] && frame->sequence == lastSequence_[c])) continue;
    written_[c] = true;
    lastSequence_[c] = frame->sequence;
    (id == CameraId::Top ? top_ : bottom_).set(std::move(*frame));
  }
}

}  // namespace splkit
