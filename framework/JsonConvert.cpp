#include "framework/JsonConvert.h"

namespace splkit {

std::string describeJson(const nlohmann::json& j) {
  std::string text = j.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return "boolean " + text;
    case nlohmann::json::value_t::string:
      return "string " + text;
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "number " + text;
    case nlohmann::json::value_t::array:
      return "array " + text;
    case nlohmann::json::value_t::object:
      return "object " + text;
    default:
      return text;
  }
}

}  // namespace splkit
