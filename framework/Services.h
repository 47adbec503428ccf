#pragma once

// What a run lends its modules besides memory, the broker and the body, looked up by type: the
// network a robot talks on (UDP on the robot, the simulated network in lockstep runs), later a log
// writer or a camera source. The framework only stores pointers; it knows nothing of what they are.

#include <map>
#include <typeindex>
#include <typeinfo>

namespace splkit {

class Services {
 public:
  // The service must outlive every module that uses it.
  template <class T>
  void provide(T* service) {
    services_[std::type_index(typeid(T))] = service;
  }
  template <class T>
  T* find() const {
    const auto it = services_.find(std::type_index(typeid(T)));
    return it == services_.end() ? nullptr : static_cast<T*>(it->second);
  }

 private:
  std::map<std::type_index, void*> services_;
};

}  // namespace splkit
