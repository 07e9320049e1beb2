#include "tools/gnplab/config_node.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace gnplab {

namespace {

std::string formatMark(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : m_node(std::move(node)), m_file(std::move(file)), m_path(std::move(path)) {}

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& displayName) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(formatMark(displayName, e.mark) + ": error: not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(displayName + ":1:1: error: expected a mapping of keys at the top level");
  return ConfigNode(root, std::make_shared<const std::string>(displayName), "");
}

ConfigNode ConfigNode::loadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": error: cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": error: cannot read file");
  return loadString(text.str(), path);
}

std::string ConfigNode::pathOf(std::string_view key) const {
  return m_path.empty() ? std::string(key) : m_path + "." + std::string(key);
}

YAML::Node ConfigNode::value(std::string_view key) const {
  m_known.emplace(key);
  const YAML::Node& node = m_node;
  return node[std::string(key)];
}

std::string ConfigNode::location(std::string_view key) const {
  const YAML::Node& node = m_node;
  const YAML::Node v = node[std::string(key)];
  if (v.IsDefined() && !v.IsNull()) return formatMark(*m_file, v.Mark());
  if (v.IsDefined()) {  // "key:" with no value: point at the key itself
    for (const auto& kv : m_node) {
      if (kv.first.Scalar() == key) return formatMark(*m_file, kv.first.Mark());
    }
  }
  return formatMark(*m_file, m_node.Mark());
}

void ConfigNode::fail(std::string_view key, const std::string& problem) const {
  throw ConfigError(location(key) + ": error: " + pathOf(key) + ": " + problem);
}

bool ConfigNode::has(std::string_view key) const { return value(key).IsDefined(); }

void ConfigNode::require(std::string_view key) const {
  if (!has(key)) fail(key, "required key is missing");
}

ConfigNode ConfigNode::map(std::string_view key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return ConfigNode(YAML::Node(YAML::NodeType::Map), m_file, pathOf(key));
  if (!v.IsMap()) fail(key, "expected a mapping of keys");
  return ConfigNode(v, m_file, pathOf(key));
}

YAML::Node ConfigNode::scalar(std::string_view key, const char* expected) const {
  const YAML::Node v = value(key);
  if (v.IsDefined() && !v.IsScalar()) fail(key, std::string("expected ") + expected);
  return v;
}

double ConfigNode::number(std::string_view key, double fallback, double min, double max) const {
  const YAML::Node v = scalar(key, "a number");
  if (!v.IsDefined()) return fallback;
  double x = 0.0;
  if (!YAML::convert<double>::decode(v, x)) fail(key, "expected a number, got '" + v.Scalar() + "'");
  if (!(x >= min && x <= max)) {
    fail(key, "expected a number in [" + formatNumber(min) + ", " + formatNumber(max) + "], got " + v.Scalar());
  }
  return x;
}

long long ConfigNode::integer(std::string_view key, long long fallback, long long min, long long max) const {
  const YAML::Node v = scalar(key, "an integer");
  if (!v.IsDefined()) return fallback;
  long long x = 0;
  if (!YAML::convert<long long>::decode(v, x)) fail(key, "expected an integer, got '" + v.Scalar() + "'");
  if (x < min || x > max) {
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + v.Scalar());
  }
  return x;
}

bool ConfigNode::flag(std::string_view key, bool fallback) const {
  const YAML::Node v = scalar(key, "true or false");
  if (!v.IsDefined()) return fallback;
  bool x = false;
  if (!YAML::convert<bool>::decode(v, x)) fail(key, "expected true or false, got '" + v.Scalar() + "'");
  return x;
}

std::string ConfigNode::text(std::string_view key, const std::string& fallback) const {
  const YAML::Node v = scalar(key, "a string");
  return v.IsDefined() ? v.Scalar() : fallback;
}

std::string ConfigNode::choice(std::string_view key, const std::string& fallback,
                               std::initializer_list<std::string_view> allowed) const {
  const std::string x = text(key, fallback);
  std::string list;
  for (std::string_view a : allowed) {
    if (a == x) return x;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  fail(key, "expected one of " + list + ", got '" + x + "'");
}

std::vector<ConfigNode> ConfigNode::sequence(std::string_view key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return {};
  if (!v.IsSequence()) fail(key, "expected a list");
  return ConfigNode(v, m_file, pathOf(key)).items();
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!m_node.IsSequence()) failHere("expected a list");
  std::vector<ConfigNode> out;
  const YAML::Node& node = m_node;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(ConfigNode(node[i], m_file, m_path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

ConfigNode ConfigNode::child(std::string_view key) const { return ConfigNode(value(key), m_file, pathOf(key)); }

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, ConfigNode>> out;
  if (!m_node.IsMap()) return out;
  for (const auto& kv : m_node) {
    const std::string key = kv.first.Scalar();
    m_known.insert(key);
    out.emplace_back(key, ConfigNode(kv.second, m_file, pathOf(key)));
  }
  return out;
}

void ConfigNode::failHere(const std::string& problem) const {
  throw ConfigError(formatMark(*m_file, m_node.Mark()) + ": error: " + (m_path.empty() ? "document" : m_path) + ": " +
                    problem);
}

double ConfigNode::asNumber(double min, double max) const {
  double x = 0.0;
  if (!m_node.IsScalar() || !YAML::convert<double>::decode(m_node, x)) {
    failHere("expected a number" + (m_node.IsScalar() ? ", got '" + m_node.Scalar() + "'" : std::string()));
  }
  if (!(x >= min && x <= max)) {
    failHere("expected a number in [" + formatNumber(min) + ", " + formatNumber(max) + "], got " + m_node.Scalar());
  }
  return x;
}

std::string ConfigNode::asText() const {
  if (!m_node.IsScalar()) failHere("expected a string");
  return m_node.Scalar();
}

void ConfigNode::finish() const {
  if (!m_node.IsMap()) return;
  for (const auto& kv : m_node) {
    const std::string key = kv.first.Scalar();
    if (m_known.count(key) != 0) continue;
    std::string list;
    for (const std::string& k : m_known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(formatMark(*m_file, kv.first.Mark()) + ": error: " + pathOf(key) + ": unknown key" +
                      (list.empty() ? std::string(" (this mapping takes no keys)") : " (expected one of: " + list + ")"));
  }
}

}  // namespace gnplab
