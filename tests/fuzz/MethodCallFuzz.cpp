// Any bytes as the JSON arguments of a call by name: the module must answer with a CallError (or the
// result), never crash or throw anything else.

#include <cstddef>
#include <cstdint>
#include <string>

#include "framework/Module.h"

namespace {

class Target final : public splkit::Module {
 public:
  Target() : Module("Target", "Fuzz target") {
    bindMethod("scale", "", {{"values", ""}, {"factor", ""}}, &Target::scale);
    bindMethod("label", "", {{"index", ""}, {"name", ""}, {"flag", ""}}, &Target::label);
    bindMethod("pose", "", {{"p", ""}}, &Target::pose);
  }
  void cycle() override {}
  std::vector<double> scale(std::vector<double> v, float f) {
    for (auto& x : v)
      x *= f;
    return v;
  }
  std::string label(std::uint8_t index, std::string name, bool flag) {
    return name + std::to_string(index) + (flag ? "!" : "");
  }
  double pose(std::array<double, 3> p) { return p[0] + p[1] + p[2]; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Target target;
  if (size < 1) return 0;
  static const char* const kMethods[] = {"scale", "label", "pose", "missing"};
  const char* method = kMethods[data[0] % 4];
  const auto args = nlohmann::json::parse(data + 1, data + size, nullptr, false);
  if (args.is_discarded()) return 0;
  try {
    target.callMethod(method, args);
  } catch (const splkit::CallError&) {
  }
  return 0;
}
