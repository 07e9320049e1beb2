#include "tools/scenario/methods_file.hpp"

#include <filesystem>

#include "tools/scenario/config_node.hpp"

namespace gnplab {

MethodsFile readMethodsFile(const std::string& path) {
  const ConfigNode root = ConfigNode::loadFile(path);
  requireFileFormat(root, "gnplab-methods", 1, "methods file");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const auto resolve = [&](const std::string& file) {
    const std::filesystem::path p(file);
    return (p.is_absolute() ? p : folder / p).lexically_normal().string();
  };
  MethodsFile out;
  if (root.has("tests_from")) out.testsFrom = resolve(root.text("tests_from", ""));
  root.require("methods");
  for (const ConfigNode& item : root.sequence("methods")) {
    if (!item.isMap()) item.failHere("expected a mapping {key, label, scenario}");
    item.require("key");
    item.require("scenario");
    MethodEntry m;
    m.key = item.label("key", "");
    m.label = item.label("label", m.key);
    m.scenario = resolve(item.text("scenario", ""));
    for (const MethodEntry& other : out.methods) {
      if (other.key == m.key) item.fail("key", "two methods have the key '" + m.key + "'");
    }
    item.finish();
    out.methods.push_back(std::move(m));
  }
  if (out.methods.empty()) root.fail("methods", "expected at least one method");
  root.finish();
  return out;
}

}  // namespace gnplab
