#include "framework/Module.h"

#include <algorithm>

namespace splkit {

PortBase::PortBase(Module* owner, std::string key, bool isOutput, Need need)
    : key_(std::move(key)), isOutput_(isOutput), need_(need) {
  owner->ports_.push_back(this);
}

ParameterBase::ParameterBase(Module* owner, std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description)) {
  owner->parameters_.push_back(this);
}

std::string MethodInfo::signature() const {
  std::string out = name + "(";
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (i > 0) out += ", ";
    out += arguments[i].name + ": " + argumentTypes[i];
  }
  return out + ") -> " + returnType;
}

Module::Module(std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description)) {}

Module::~Module() = default;

Time Module::now() const {
  return memory().now();
}

Memory& Module::memory() const {
  if (env_.memory == nullptr)
    throw std::logic_error("module '" + name_ + "' has no memory: it was not placed");
  return *env_.memory;
}

void Module::configure(const ConfigNode& section) {
  if (!section.isDefined() || section.isNull()) {
    configureExtra(section);
    return;
  }
  std::vector<std::string> allowed;
  for (const auto* p : parameters_)
    allowed.push_back(p->name());
  for (auto& k : extraConfigKeys())
    allowed.push_back(std::move(k));
  section.checkKeys(allowed);
  for (auto* p : parameters_) {
    if (section.has(p->name())) p->configure(section[p->name()]);
  }
  configureExtra(section);
}

const MethodInfo* Module::findMethod(std::string_view name) const {
  for (const auto& m : methods_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

void Module::addMethod(MethodInfo info) {
  if (findMethod(info.name) != nullptr) {
    throw std::logic_error("module '" + name_ + "' binds method '" + info.name + "' twice");
  }
  methods_.push_back(std::move(info));
}

void detail::checkArity(const std::string& qualified, const std::vector<ArgumentDoc>& docs,
                        const nlohmann::json& args, std::size_t expected) {
  if (!args.is_array())
    throw CallError(qualified + ": arguments must be a JSON array, got " + describeJson(args));
  if (args.size() != expected) {
    std::string names;
    for (const auto& d : docs)
      names += (names.empty() ? "" : ", ") + d.name;
    throw CallError(qualified + " takes " + std::to_string(expected) + " argument" +
                    (expected == 1 ? "" : "s") + (names.empty() ? "" : " (" + names + ")") + ", got " +
                    std::to_string(args.size()));
  }
}

nlohmann::json Module::callMethod(std::string_view method, const nlohmann::json& arguments) {
  const MethodInfo* m = findMethod(method);
  if (m == nullptr) {
    std::string known;
    for (const auto& x : methods_)
      known += (known.empty() ? "" : ", ") + x.name;
    throw CallError("module '" + name_ + "' has no method '" + std::string(method) + "'" +
                    (known.empty() ? " (it binds none)" : " (methods: " + known + ")"));
  }
  std::lock_guard guard(lock_);
  return m->invoke(arguments);
}

void ParameterBase::describeInto(nlohmann::json& rows) const {
  rows.push_back({{"name", name()},
                  {"type", typeName()},
                  {"value", valueJson()},
                  {"range", rangeText()},
                  {"description", description()}});
}

nlohmann::json Module::describe() const {
  nlohmann::json out = {{"name", name_}, {"description", description_}};
  auto& inputs = out["inputs"] = nlohmann::json::array();
  auto& outputs = out["outputs"] = nlohmann::json::array();
  for (const auto* p : ports_) {
    nlohmann::json port = {{"key", p->key()}, {"type", p->typeName()}};
    if (p->isOutput()) {
      outputs.push_back(port);
    } else {
      port["optional"] = p->optional();
      inputs.push_back(port);
    }
  }
  auto& params = out["parameters"] = nlohmann::json::array();
  for (const auto* p : parameters_)
    p->describeInto(params);
  auto& methods = out["methods"] = nlohmann::json::array();
  for (const auto& m : methods_) {
    methods.push_back({{"signature", m.signature()}, {"description", m.description}});
  }
  return out;
}

namespace detail {

void ModuleControl::setEnvironment(Module& m, const ModuleEnvironment& env) {
  m.env_ = env;
}
void ModuleControl::setPlacement(Module& m, const Placement* placement) {
  m.placement_ = placement;
}
const Placement* ModuleControl::placement(const Module& m) {
  return m.placement_;
}
std::vector<SubscriptionId> ModuleControl::takeSubscriptions(Module& m) {
  return std::exchange(m.subscriptions_, {});
}

}  // namespace detail

}  // namespace splkit
