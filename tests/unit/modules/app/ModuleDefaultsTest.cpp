// One source of truth for every parameter: config/modules.yaml may set a module's parameter only to a value
// other than the default its code declares (a default written in both places drifts).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/Config.h"
#include "framework/Module.h"
#include "framework/ModuleFactory.h"
#include "modules/app/ModuleRegistry.h"

namespace splkit {
namespace {

// The paths of a parameter section's leaves ("safe_pose", "walk.step_height").
void leaves(const ConfigNode& node, const std::string& path, std::vector<std::string>& out) {
  if (!node.isMap()) {
    out.push_back(path);
    return;
  }
  for (const std::string& key : node.keys())
    leaves(node[key], path.empty() ? key : path + "." + key, out);
}

// A leaf's value as YAML flow text (a scalar, or a sequence of them).
std::string flow(const ConfigNode& node) {
  if (!node.isSequence()) return node.scalar();
  std::string out = "[";
  for (const ConfigNode& e : node.elements())
    out += (out.size() > 1 ? ", " : "") + flow(e);
  return out + "]";
}

// A section that sets only `path` to its value in `section`.
std::string onlyLeaf(const ConfigNode& section, const std::string& path) {
  std::string yaml;
  std::string indent;
  ConfigNode node = section;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    node = node[key];
    if (dot == std::string::npos) return yaml + indent + key + ": " + flow(node) + "\n";
    yaml += indent + key + ":\n";
    indent += "  ";
    start = dot + 1;
  }
}

bool isParameter(const Module& m, const std::string& path) {
  const std::string top = path.substr(0, path.find('.'));
  for (const ParameterBase* p : m.parameters())
    if (p->name() == top) return true;
  return false;
}

}  // namespace

TEST(ModuleDefaults, ModulesYamlSetsNoParameterToTheDefaultItsCodeDeclares) {
  ModuleFactory factory;
  registerModules(factory);
  const Config config = Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/modules.yaml");
  const ConfigNode modules = config.root()["modules"];
  for (const std::string& name : modules.keys()) {
    const ModuleFactory::Entry* entry = factory.find(name);
    ASSERT_NE(entry, nullptr) << "modules.yaml names unknown module " << name;
    std::vector<std::string> paths;
    leaves(modules[name], "", paths);
    for (const std::string& path : paths) {
      const auto module = entry->make();
      if (!isParameter(*module, path) || !modules[name].isMap()) continue;
      const nlohmann::json before = module->describe()["parameters"];
      const Config one = Config::fromString(onlyLeaf(modules[name], path), "leaf.yaml");
      module->configure(one.root());
      if (module->describe()["parameters"] == before)
        ADD_FAILURE() << "config/modules.yaml: " << name << "." << path
                      << " restates the default in the code";
    }
  }
}

}  // namespace splkit
