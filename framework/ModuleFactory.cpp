#include "framework/ModuleFactory.h"

#include <stdexcept>

namespace splkit {

void ModuleFactory::add(std::string name, std::string description, Make make) {
  if (find(name) != nullptr) throw std::logic_error("module factory: '" + name + "' is registered twice");
  entries_.push_back({std::move(name), std::move(description), std::move(make)});
}

const ModuleFactory::Entry* ModuleFactory::find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace splkit
