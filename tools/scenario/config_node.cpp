#include "tools/scenario/config_node.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include "sim/number_text.hpp"
#include "tools/scenario/input_file.hpp"

namespace gnplab {

struct ConfigNode::Node {
  YAML::Node yaml;
  std::set<std::string, std::less<>> known;  ///< keys read so far (finish() rejects the rest)
  std::string origin;  ///< where the nearest enclosing node written in the file is (a default mapping has no place)
};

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

ConfigNode::ConfigNode(std::shared_ptr<Node> node, std::shared_ptr<const std::string> file, std::string path)
    : m_node(std::move(node)), m_file(std::move(file)), m_path(std::move(path)) {}

bool ConfigNode::isMap() const { return m_node->yaml.IsMap(); }
bool ConfigNode::isSequence() const { return m_node->yaml.IsSequence(); }
bool ConfigNode::isScalar() const { return m_node->yaml.IsScalar(); }
bool ConfigNode::isDefined() const { return m_node->yaml.IsDefined(); }

std::string ConfigNode::emit() const {
  YAML::Emitter out;
  out << m_node->yaml;
  return std::string(out.c_str()) + "\n";
}

void ConfigNode::set(std::string_view key, const std::string& value) const {
  m_node->known.emplace(key);
  m_node->yaml[std::string(key)] = value;
}

void ConfigNode::set(std::string_view key, const std::vector<double>& values) const {
  m_node->known.emplace(key);
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (double v : values) list.push_back(numberText(v));
  m_node->yaml[std::string(key)] = list;
}

template <class T>
void ConfigNode::fillDefault(std::string_view key, const T& fallback) const {
  if constexpr (std::is_same_v<T, double>) {
    m_node->yaml[std::string(key)] = numberText(fallback);
  } else {
    m_node->yaml[std::string(key)] = fallback;
  }
}

namespace {

/// yaml-cpp's message for a document nested deeper than its parser allows.
constexpr std::string_view kYamlDepthMessage = "bad file";

/// Every mapping of the document has each key once: yaml-cpp keeps duplicates and lets the
/// first win, which would hide the second from every check.
void checkUniqueKeys(const YAML::Node& node, const std::string& file) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) checkUniqueKeys(item, file);
  } else if (node.IsMap()) {
    std::vector<YAML::Node> keys;
    for (const auto& kv : node) {
      for (const YAML::Node& earlier : keys) {
        if (earlier.IsScalar() && kv.first.IsScalar() && earlier.Scalar() == kv.first.Scalar()) {
          throw ConfigError(formatMark(file, kv.first.Mark()) + ": error: duplicate key '" + messageText(kv.first.Scalar()) + "'" +
                            " (first given at line " + std::to_string(earlier.Mark().line + 1) + ")");
        }
      }
      keys.push_back(kv.first);
      checkUniqueKeys(kv.second, file);
    }
  }
}

/// One pass over the parser's events, before any node is built, that finds what walking the
/// nodes could not survive:
/// - where each document of the stream starts (the mark of its first node). Written by hand
///   because yaml-cpp 0.7's LoadAll can loop for ever on some malformed input, pushing one null
///   document after another until memory runs out (found by tests/fuzz; fixed upstream after
///   0.8, jbeder/yaml-cpp#1319): gnplab asks the parser for two documents at most;
/// - a cyclic alias (`x: &a [*a]`): yaml-cpp shares the node, and every walk of it recurses
///   for ever;
/// - a document too large to read, counting every alias as the nodes it stands for: nine levels
///   of ten aliases ("billion laughs") are 10^9 nodes in a few hundred bytes. yaml-cpp's nodes
///   take about 1 KB each once gnplab reads them, so the limit also bounds a run's memory.
class DocumentScan final : public YAML::EventHandler {
 public:
  DocumentScan(const std::string& file, std::uint64_t maxNodes) : m_file(file), m_maxNodes(maxNodes) {}

  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark&) override {
    m_first = true;
    m_sizes.clear();  // anchors belong to their document
    m_nodes = 0;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override { leaf(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark);
    for (const Open& o : m_open) {
      if (o.anchor == anchor) {
        throw ConfigError(formatMark(m_file, mark) + ": error: this alias refers to a node that contains it (the anchor at line " +
                          std::to_string(o.mark.line + 1) + "): a cyclic alias cannot be read");
      }
    }
    const auto size = m_sizes.find(anchor);
    add(mark, size == m_sizes.end() ? 1 : size->second);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    YAML::Mark mark;
    std::uint64_t nodesBefore;  ///< the document's nodes before this collection started
  };

  void node(const YAML::Mark& mark) {
    if (m_first) starts.push_back(mark);
    m_first = false;
  }
  void add(const YAML::Mark& mark, std::uint64_t nodes) {
    m_nodes += nodes;
    if (m_nodes > m_maxNodes) {
      throw ConfigError(formatMark(m_file, mark) + ": error: the document has more than " + std::to_string(m_maxNodes) +
                        " nodes here (every alias counted as the nodes it stands for); gnplab reads at most " +
                        std::to_string(m_maxNodes));
    }
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    node(mark);
    add(mark, 1);
    if (anchor != YAML::NullAnchor) m_sizes[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    node(mark);
    m_open.push_back({anchor, mark, m_nodes});
    add(mark, 1);
  }
  void close() {
    const Open o = m_open.back();
    m_open.pop_back();
    if (o.anchor != YAML::NullAnchor) m_sizes[o.anchor] = m_nodes - o.nodesBefore;
  }

  const std::string& m_file;
  std::uint64_t m_maxNodes;
  bool m_first = false;
  std::uint64_t m_nodes = 0;
  std::vector<Open> m_open;
  std::unordered_map<YAML::anchor_t, std::uint64_t> m_sizes;  ///< nodes an anchor stands for, aliases expanded
};

}  // namespace

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& displayName) {
  DocumentScan documents(displayName, kMaxYamlNodes);
  YAML::Node root;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (documents.starts.size() < 2 && parser.HandleNextDocument(documents)) {
    }
    if (documents.starts.size() < 2) root = YAML::Load(text);  // the one document, as nodes
  } catch (const YAML::ParserException& e) {
    const std::string why = e.msg == kYamlDepthMessage ? "nested too deeply (yaml-cpp reads about 500 levels)" : e.msg;
    throw ConfigError(formatMark(displayName, e.mark) + ": error: not valid YAML: " + why);
  }
  if (documents.starts.size() > 1) {
    throw ConfigError(formatMark(displayName, documents.starts[1]) +
                      ": error: a second YAML document starts here; the file must be one document, wholly read "
                      "(remove '---' or '...', and check that the first key is not indented)");
  }
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(displayName + ":1:1: error: empty file, expected a mapping of keys");
  if (!root.IsMap()) throw ConfigError(displayName + ":1:1: error: expected a mapping of keys at the top level");
  checkUniqueKeys(root, displayName);
  return ConfigNode(std::make_shared<Node>(Node{root, {}, displayName + ":1:1"}), std::make_shared<const std::string>(displayName), "");
}

ConfigNode ConfigNode::loadFile(const std::string& path, InputFile* read) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  if (read) *read = InputFile{std::filesystem::absolute(path).lexically_normal().string(), text.size(), contentDigest(text)};
  return loadString(text, path);
}

std::string ConfigNode::pathOf(std::string_view key) const {
  return m_path.empty() ? std::string(key) : m_path + "." + std::string(key);
}

namespace {

/// The value of a key without inserting it (a non-const operator[] would add a null).
YAML::Node lookup(const YAML::Node& map, std::string_view key) { return map[std::string(key)]; }

}  // namespace

ConfigNode ConfigNode::at(std::string_view key) const {
  m_node->known.emplace(key);
  return ConfigNode(std::make_shared<Node>(Node{lookup(m_node->yaml, key), {}, here()}), m_file, pathOf(key));
}

std::string ConfigNode::location(std::string_view key) const {
  const YAML::Node v = m_node->yaml.IsMap() ? lookup(m_node->yaml, key) : YAML::Node();
  if (v.IsDefined() && !v.IsNull() && !v.Mark().is_null()) return formatMark(*m_file, v.Mark());
  if (v.IsDefined() && m_node->yaml.IsMap()) {  // "key:" with no value: point at the key itself
    for (const auto& kv : m_node->yaml) {
      if (kv.first.Scalar() == key && !kv.first.Mark().is_null()) return formatMark(*m_file, kv.first.Mark());
    }
  }
  return here();
}

std::string ConfigNode::here() const {
  const YAML::Mark mark = m_node->yaml.IsDefined() ? m_node->yaml.Mark() : YAML::Mark::null_mark();
  return mark.is_null() ? m_node->origin : formatMark(*m_file, mark);
}

void ConfigNode::fail(std::string_view key, const std::string& problem) const {
  throw ConfigError(location(key) + ": error: " + pathOf(key) + ": " + problem);
}

bool ConfigNode::has(std::string_view key) const { return at(key).isDefined(); }

void ConfigNode::require(std::string_view key) const {
  if (!has(key)) fail(key, "required key is missing");
}

ConfigNode ConfigNode::map(std::string_view key) const {
  ConfigNode v = at(key);
  if (!v.isDefined()) {  // an absent mapping is an empty one, added so that its defaults are recorded
    fillDefault(key, YAML::Node(YAML::NodeType::Map));
    return at(key);
  }
  if (!v.isMap()) fail(key, "expected a mapping of keys");
  return v;
}

namespace {

YAML::Node scalarOf(const ConfigNode& parent, std::string_view key, const YAML::Node& v, const char* expected) {
  if (v.IsDefined() && !v.IsScalar()) parent.fail(key, std::string("expected ") + expected);
  return v;
}

}  // namespace

namespace {
thread_local KeyReadRecorder* t_recorder = nullptr;
}  // namespace

KeyReadRecorder::KeyReadRecorder() : m_previous(t_recorder) { t_recorder = this; }
KeyReadRecorder::~KeyReadRecorder() { t_recorder = m_previous; }

bool ConfigNode::recordingReads() { return t_recorder != nullptr; }

void ConfigNode::noteRead(std::string_view key, KeyRead read) const {
  std::string path = pathOf(key);  // list indices dropped: "environments[3].x" -> "environments[].x"
  for (std::size_t open = path.find('['); open != std::string::npos; open = path.find('[', open + 1)) {
    path.erase(open + 1, path.find(']', open) - open - 1);
  }
  read.path = path;
  read.file = m_file ? *m_file : std::string();
  const std::pair<std::string, std::string> at{read.file, path};
  t_recorder->m_reads[at] = std::move(read);
}

double ConfigNode::number(std::string_view key, double fallback, double min, double max) const {
  if (recordingReads()) noteRead(key, KeyRead{.type = "number", .fallback = formatNumber(fallback), .min = formatNumber(min), .max = formatNumber(max)});
  const YAML::Node v = scalarOf(*this, key, at(key).m_node->yaml, "a number");
  if (!v.IsDefined()) {
    // The resolved scenario is validated, not only what was written: a default that other keys
    // put out of range (a start outside a smaller pitch) is an error too.
    if (!(fallback >= min && fallback <= max)) {
      fail(key, "the default " + formatNumber(fallback) + " is outside [" + formatNumber(min) + ", " + formatNumber(max) +
                    "] given the other settings; set " + pathOf(key));
    }
    fillDefault(key, fallback);
    return fallback;
  }
  double x = 0.0;
  if (!YAML::convert<double>::decode(v, x)) fail(key, "expected a number, got '" + messageText(v.Scalar()) + "'");
  if (!(x >= min && x <= max)) {
    fail(key, "expected a number in [" + formatNumber(min) + ", " + formatNumber(max) + "], got " + messageText(v.Scalar()));
  }
  return x;
}

long long ConfigNode::integer(std::string_view key, long long fallback, long long min, long long max) const {
  if (recordingReads()) noteRead(key, KeyRead{.type = "integer", .fallback = std::to_string(fallback), .min = std::to_string(min), .max = std::to_string(max)});
  const YAML::Node v = scalarOf(*this, key, at(key).m_node->yaml, "an integer");
  if (!v.IsDefined()) {
    if (fallback < min || fallback > max) {
      fail(key, "the default " + std::to_string(fallback) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) +
                    "] given the other settings; set " + pathOf(key));
    }
    fillDefault(key, fallback);
    return fallback;
  }
  long long x = 0;
  if (!YAML::convert<long long>::decode(v, x)) fail(key, "expected an integer, got '" + messageText(v.Scalar()) + "'");
  if (x < min || x > max) {
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + messageText(v.Scalar()));
  }
  return x;
}

bool ConfigNode::flag(std::string_view key, bool fallback) const {
  if (recordingReads()) noteRead(key, KeyRead{.type = "flag", .fallback = fallback ? "true" : "false"});
  const YAML::Node v = scalarOf(*this, key, at(key).m_node->yaml, "true or false");
  if (!v.IsDefined()) {
    fillDefault(key, fallback);
    return fallback;
  }
  bool x = false;
  if (!YAML::convert<bool>::decode(v, x)) fail(key, "expected true or false, got '" + messageText(v.Scalar()) + "'");
  return x;
}

std::string ConfigNode::text(std::string_view key, const std::string& fallback) const {
  if (recordingReads()) noteRead(key, KeyRead{.type = "text", .fallback = fallback});
  const YAML::Node v = scalarOf(*this, key, at(key).m_node->yaml, "a string");
  if (v.IsDefined()) return v.Scalar();
  fillDefault(key, fallback);
  return fallback;
}

std::string ConfigNode::label(std::string_view key, const std::string& fallback) const {
  std::string s = text(key, fallback);
  if (!isPrintableText(s)) {
    fail(key, "'" + messageText(s) + "' holds a control character or invalid UTF-8; it is shown in progress lines, tables and "
                                      "pictures, so give printable text on one line");
  }
  return s;
}

std::vector<ConfigNode> ConfigNode::sequence(std::string_view key) const {
  const ConfigNode v = at(key);
  if (!v.isDefined()) return {};
  if (!v.isSequence()) fail(key, "expected a list");
  return v.items();
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!isSequence()) failHere("expected a list");
  std::vector<ConfigNode> out;
  const YAML::Node& node = m_node->yaml;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(ConfigNode(std::make_shared<Node>(Node{node[i], {}, here()}), m_file, m_path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

ConfigNode ConfigNode::child(std::string_view key) const { return at(key); }

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, ConfigNode>> out;
  if (!isMap()) return out;
  for (const auto& kv : m_node->yaml) {
    const std::string key = kv.first.Scalar();
    m_node->known.insert(key);
    out.emplace_back(key, ConfigNode(std::make_shared<Node>(Node{kv.second, {}, here()}), m_file, pathOf(key)));
  }
  return out;
}

void ConfigNode::failHere(const std::string& problem) const {
  throw ConfigError(here() + ": error: " + (m_path.empty() ? "document" : m_path) + ": " +
                    problem);
}

double ConfigNode::asNumber(double min, double max) const {
  const YAML::Node& node = m_node->yaml;
  double x = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, x)) {
    failHere("expected a number" + (node.IsScalar() ? ", got '" + messageText(node.Scalar()) + "'" : std::string()));
  }
  if (!(x >= min && x <= max)) {
    failHere("expected a number in [" + formatNumber(min) + ", " + formatNumber(max) + "], got " + messageText(node.Scalar()));
  }
  return x;
}

std::string ConfigNode::asText() const {
  if (!isScalar()) failHere("expected a string");
  return m_node->yaml.Scalar();
}

void ConfigNode::finish() const {
  if (!isMap()) return;
  const auto& known = m_node->known;
  for (const auto& kv : m_node->yaml) {
    const std::string key = kv.first.Scalar();
    if (known.count(key) != 0) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(formatMark(*m_file, kv.first.Mark()) + ": error: " + pathOf(messageText(key)) + ": unknown key" +
                      (list.empty() ? std::string(" (this mapping takes no keys)") : " (expected one of: " + list + ")"));
  }
}

void requireFileFormat(const ConfigNode& root, std::string_view format, long long version, std::string_view what) {
  root.require("format");
  if (root.text("format", "") != format) root.fail("format", "expected '" + std::string(format) + "'");
  root.require("version");
  if (root.integer("version", 0, 0, 1000) != version) {
    root.fail("version", "this gnplab reads " + std::string(what) + " version " + std::to_string(version));
  }
}

}  // namespace gnplab
