#pragma once

// What a run lends its modules besides memory, the broker and the body, looked up by type: the
// network a robot talks on (UDP on the robot, the simulated network in lockstep runs), the robot and
// field models read once from the configuration, later a log writer. The framework only stores
// pointers; it knows nothing of what they are.
//
// A service provided as const (provide<const RobotDescription>(&robot)) is found as const only
// (find<const RobotDescription>()); asking for it as mutable is a programming error and throws
// std::logic_error, so constness never leaks away. A mutable service may be found either way.

#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <typeinfo>

namespace splkit {

class Services {
 public:
  // The service must outlive every module that uses it.
  template <class T>
  void provide(T* service) {
    services_[std::type_index(typeid(T))] = {const_cast<void*>(static_cast<const void*>(service)),
                                             std::is_const_v<T>};
  }
  // Null when nobody provided a T.
  template <class T>
  T* find() const {
    const auto it = services_.find(std::type_index(typeid(T)));
    if (it == services_.end()) return nullptr;
    if constexpr (!std::is_const_v<T>) {
      if (it->second.readOnly)
        throw std::logic_error(std::string("service ") + typeid(T).name() +
                               " was provided read-only: find it as const");
    }
    return static_cast<T*>(it->second.service);
  }

 private:
  struct Entry {
    void* service = nullptr;
    bool readOnly = false;  // provided as const: handed out as const only
  };
  // typeid drops const, so T and const T share an entry.
  std::map<std::type_index, Entry> services_;
};

}  // namespace splkit
