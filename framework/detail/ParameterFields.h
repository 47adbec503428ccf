#pragma once

// How Parameter<S> reads a parameter struct (framework/Fields.h) from configuration and describes it: field
// by field, by the names, ranges and descriptions of the struct's visit(), nested structs as nested maps.

#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/Config.h"
#include "framework/Fields.h"
#include "framework/JsonConvert.h"
#include "framework/MemoryTypes.h"

namespace splkit::detail {

// Sets each field `node` names (the rest keep their values). Unknown keys, wrong types and values outside
// a field's range are ConfigErrors at the offending entry. Checks across fields stay with the library that
// takes the struct (WalkEngine's validate()), which the module runs at init.
template <ParameterStruct S>
void configureFields(const ConfigNode& node, S& s) {
  if (!node.isMap()) node.failExpected("a map of " + std::string(typeName<S>()) + " fields");
  std::vector<std::string> names;
  s.visit([&names](const char* name, const auto&, const auto&) { names.emplace_back(name); });
  node.checkKeys(names);
  s.visit([&node](const char* name, const auto& field, const auto& spec) {
    if (!node.has(name)) return;
    using F = std::decay_t<decltype(field)>;
    // visit() is const (memory hashes through it); the struct itself is ours and not const.
    F& target = const_cast<F&>(field);
    const ConfigNode child = node[name];
    if constexpr (ParameterStruct<F>) {
      configureFields(child, target);
    } else {
      F value = child.as<F>();
      if constexpr (std::is_same_v<std::decay_t<decltype(spec)>, Within>)
        if (!fields::inRange(value, spec))
          child.fail(fields::rangeError(name, static_cast<double>(value), spec));
      target = std::move(value);
    }
  });
}

// One row per field, as Module::describe lists parameters ("walk.step_duration", type, value, range, what).
template <ParameterStruct S>
void describeFields(const S& s, const std::string& prefix, nlohmann::json& rows) {
  s.visit([&](const char* name, const auto& field, const auto& spec) {
    using F = std::decay_t<decltype(field)>;
    const std::string path = prefix + "." + name;
    if constexpr (ParameterStruct<F>) {
      describeFields(field, path, rows);
    } else {
      std::string range;
      if constexpr (std::is_same_v<std::decay_t<decltype(spec)>, Within>)
        range = "[" + fields::number(spec.lo) + ", " + fields::number(spec.hi) + "]";
      rows.push_back({{"name", path},
                      {"type", typeName<F>()},
                      {"value", valueToJson(field)},
                      {"range", range},
                      {"description", spec.doc}});
    }
  });
}

}  // namespace splkit::detail
