#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/Module.h"

namespace splkit {

// Makes modules by name for the controller. The program registers every module it knows (the splkit
// program is the only place that knows them all); tests register their own.
class ModuleFactory {
 public:
  using Make = std::function<std::shared_ptr<Module>()>;
  struct Entry {
    std::string name;
    std::string description;
    Make make;
  };

  void add(std::string name, std::string description, Make make);
  template <class M>
  void add(std::string name, std::string description) {
    add(std::move(name), std::move(description), [] { return std::make_shared<M>(); });
  }
  // By the name and description the module declares (M::kName, M::kDescription, which its constructor
  // passes to Module too), so they are written once.
  template <class M>
  void add() {
    add<M>(M::kName, M::kDescription);
  }
  const Entry* find(const std::string& name) const;
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace splkit
