#pragma once
/// Reading YAML configuration with errors a user can act on: every problem names
/// file:line:column, the key path and what was expected; unknown keys are errors.
/// Reading also resolves: a key that is absent takes the caller's default, and that default
/// is written into the document, so `emit()` of the root after reading is the complete
/// configuration that was used (scenario.resolved.yaml). yaml-cpp stays out of this header.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/enum_names.hpp"
#include "sim/message_text.hpp"
#include "tools/scenario/input_file.hpp"

namespace gnplab {

/// A configuration problem; what() is the complete message, "file:line:column: key: problem".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most nodes a YAML document may have, every alias counted as the nodes it stands for [ours]:
/// a larger one is refused where it passes the limit. It bounds the memory and time of reading
/// any gnplab file (about 1 KB a node once read); the largest shipped file, a 200-individual
/// checkpoint, has about 12 000.
inline constexpr std::uint64_t kMaxYamlNodes = 250'000;

class ConfigNode;
/// The header every gnplab artefact file opens with: `format: FORMAT` and `version: VERSION`,
/// both required; anything else is a located error naming `what` ("Q-table").
void requireFileFormat(const ConfigNode& root, std::string_view format, long long version, std::string_view what);

/// A key a reader asked for, as it asked: what docs/scenarios.md is checked against (the readers
/// are the one table of every key, its type, range and default).
struct KeyRead {
  std::string file{};      ///< the file (or display name) it was read from
  std::string path{};      ///< "task.environments[].robot.x": list indices written []
  std::string type{};      ///< number, integer, flag, text, choice
  std::string fallback{};  ///< the default as text
  std::string min{}, max{};  ///< a number's or an integer's range, as text
  std::string choices{};   ///< a choice's names: "a, b, c"
};

/// While one lives, every key read on this thread is recorded (the last reading of a key of a
/// file wins).
class KeyReadRecorder {
 public:
  KeyReadRecorder();
  ~KeyReadRecorder();
  KeyReadRecorder(const KeyReadRecorder&) = delete;
  KeyReadRecorder& operator=(const KeyReadRecorder&) = delete;
  /// Every key read so far, by file and path.
  const std::map<std::pair<std::string, std::string>, KeyRead>& reads() const { return m_reads; }

 private:
  friend class ConfigNode;
  std::map<std::pair<std::string, std::string>, KeyRead> m_reads;
  KeyReadRecorder* m_previous;
};

/// A mapping in a YAML document. Every key read is remembered as known; finish() rejects
/// the rest. Absent optional keys take the caller's default.
class ConfigNode {
 public:
  /// Parse a file; throws ConfigError if it cannot be read or is not YAML, or is not a mapping.
  /// `read`, when given, is set to the file's absolute path, size and content digest.
  static ConfigNode loadFile(const std::string& path, InputFile* read = nullptr);
  /// Parse text (tests, embedded documents) under a display name.
  static ConfigNode loadString(const std::string& text, const std::string& displayName);

  /// The node as YAML text: after reading, every default is filled in.
  std::string emit() const;
  /// Replace (or add) a scalar value: a path made absolute, a command-line override.
  void set(std::string_view key, const std::string& value) const;
  /// Replace (or add) a list of numbers.
  void set(std::string_view key, const std::vector<double>& values) const;

  /// True if the key is present (the key becomes known).
  bool has(std::string_view key) const;
  /// A nested mapping; an absent key gives an empty mapping.
  ConfigNode map(std::string_view key) const;
  /// A number within [min, max].
  double number(std::string_view key, double fallback, double min, double max) const;
  /// An integer within [min, max].
  long long integer(std::string_view key, long long fallback, long long min, long long max) const;
  /// true or false.
  bool flag(std::string_view key, bool fallback) const;
  /// A string.
  std::string text(std::string_view key, const std::string& fallback) const;
  /// A string shown to people (a name in progress lines, tables, pictures): printable UTF-8, no
  /// control byte (ESC would reach a terminal) and no line break.
  std::string label(std::string_view key, const std::string& fallback) const;
  /// One of an enumeration's names (its `{enum, name}` table).
  template <class E, std::size_t N>
  E choice(std::string_view key, E fallback, const std::array<EnumName<E>, N>& table) const {
    const std::string name = text(key, std::string(enumName(table, fallback)));
    if (recordingReads()) noteRead(key, KeyRead{.type = "choice", .fallback = std::string(enumName(table, fallback)), .choices = enumNames(table)});
    if (const auto value = parseEnum(table, name)) return *value;
    fail(key, "expected " + enumNames(table) + ", got '" + messageText(name) + "'");
  }
  /// A key that must be present: throws naming it if it is absent.
  void require(std::string_view key) const;

  /// The items of a sequence (an absent key gives none); item i is a node at "key[i]".
  std::vector<ConfigNode> sequence(std::string_view key) const;
  /// The items of this node, which must be a sequence; item i is at "path[i]".
  std::vector<ConfigNode> items() const;
  /// A node for the value of a key whatever its type (check with isMap() and friends).
  ConfigNode child(std::string_view key) const;
  /// Every key of this mapping with its value (all become known): for free-form mappings.
  std::vector<std::pair<std::string, ConfigNode>> entries() const;

  bool isMap() const;
  bool isSequence() const;
  bool isScalar() const;
  bool isDefined() const;
  /// This node as a number within [min, max].
  double asNumber(double min, double max) const;
  /// This node as a string.
  std::string asText() const;
  /// The path of this node ("controller.steering.inputs[0]").
  const std::string& path() const { return m_path; }
  /// Throw a ConfigError located at this node.
  [[noreturn]] void failHere(const std::string& problem) const;

  /// Throws for the first key that nothing read, listing the keys this mapping accepts.
  void finish() const;

  /// Throw a ConfigError located at a key (at this mapping when the key is absent).
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;
  /// "file:line:column" of a key's value, or of this mapping when absent.
  std::string location(std::string_view key) const;
  /// The dotted path of a key in this mapping.
  std::string pathOf(std::string_view key) const;

 private:
  struct Node;  // the yaml-cpp node and the keys read from it
  ConfigNode(std::shared_ptr<Node> node, std::shared_ptr<const std::string> file, std::string path);
  ConfigNode at(std::string_view key) const;
  /// "file:line:column" of this node, or of the nearest enclosing node that the file contains.
  std::string here() const;
  template <class T>
  void fillDefault(std::string_view key, const T& fallback) const;
  /// A KeyReadRecorder lives on this thread; noteRead records a read with it.
  static bool recordingReads();
  void noteRead(std::string_view key, KeyRead read) const;

  std::shared_ptr<Node> m_node;
  std::shared_ptr<const std::string> m_file;
  std::string m_path;
};

}  // namespace gnplab
