#pragma once
/// A methods file: the methods `gnplab compare-methods` measures side by side, each a scenario
/// with a short key (the chart's axis) and a label (the table's row), and the held-out suite
/// they are all measured on.
#include <optional>
#include <string>
#include <vector>

namespace gnplab {

struct MethodEntry {
  std::string key;       ///< short: "2b"
  std::string label;     ///< "Fuzzy-RL (2b)"
  std::string scenario;  ///< its scenario file (relative paths are read from the methods file's folder)
};

struct MethodsFile {
  std::vector<MethodEntry> methods;
  std::optional<std::string> testsFrom;  ///< the suite's scenario file, as scenario paths are
};

/// Read and check a methods file (format gnplab-methods, version 1); throws ConfigError located
/// at the file, line and key.
MethodsFile readMethodsFile(const std::string& path);

}  // namespace gnplab
