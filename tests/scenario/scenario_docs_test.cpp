// docs/scenarios.md against the readers: every key that reading the shipped scenarios asks for
// has a row in the document with its type, its default and its range as the reader has them
// (a bound or default written as another key, `field.width_cm`, is taken as documented). A key
// added, or a default or range changed, without the document fails here, naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_support.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {
namespace {

namespace fs = std::filesystem;

/// A table row of the document whose first cell is a key in backticks.
struct DocRow {
  std::string key, type, range, fallback;
  int line = 0;
};

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {  // after the leading |
    if (row[i] == '|' && row[i - 1] != '\\') {
      const std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return out;
}

std::vector<DocRow> docRows(const fs::path& path) {
  std::vector<DocRow> rows;
  std::istringstream in(test::readFile(path));
  int line = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    if (text.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> c = cells(text);
    if (c.size() < 4) continue;
    const std::size_t close = c[0].find('`', 1);
    rows.push_back({c[0].substr(1, close - 1), c[1], c[2], c[3], line});
  }
  return rows;
}

/// The numbers written in a cell (10^8 as 1e8).
std::vector<double> numbers(std::string text) {
  text = std::regex_replace(text, std::regex(R"((\d+)\^(\d+))"), "$1e$2");
  std::vector<double> out;
  const std::regex number(R"(-?\d+(\.\d+)?(e[+-]?\d+)?)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) out.push_back(std::stod(it->str()));
  return out;
}

bool mentions(const std::string& cell, const std::string& number) {
  const double x = std::stod(number);
  for (const double y : numbers(cell)) {
    if (std::abs(x - y) <= 1e-5 * std::max(1.0, std::abs(x))) return true;
  }
  return false;
}

/// A default or a bound given as another key or in words ("as `start.robot`", "the file's stem",
/// "1–the population").
bool derived(const std::string& cell) {
  return cell.find('`') != std::string::npos || cell.find("as ") != std::string::npos || cell.find("the ") != std::string::npos;
}

/// The names of an enumNames() text: "a, b or c".
std::vector<std::string> choiceNames(const std::string& text) {
  std::vector<std::string> names;
  const std::regex name(R"([A-Za-z0-9_]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), name); it != std::sregex_iterator(); ++it) {
    if (it->str() != "or") names.push_back(it->str());
  }
  return names;
}

/// Keys whose documented range is narrower than the reader's, and why.
const std::map<std::string, std::string> kNarrowerInTheDocument{
    {"version", "read as an integer, then checked against the format versions gnplab reads"},
};

/// Why no row documents the read, or "" when one does.
std::string undocumented(const KeyRead& read, const std::vector<const DocRow*>& rows) {
  std::string why;
  for (const DocRow* row : rows) {
    std::string problem;
    const bool named = read.type == "text" && row->type.find("choice") != std::string::npos;  // a choice read as text (controller.type)
    if (row->type.find(read.type) == std::string::npos && !named) {
      problem = "type '" + row->type + "', the reader reads a " + read.type;
    } else if (read.type == "number" || read.type == "integer") {
      const bool rangeOk = derived(row->range) || (mentions(row->range, read.min) && mentions(row->range, read.max)) ||
                           row->range.find("±") != std::string::npos;
      const bool fallbackOk = derived(row->fallback) || row->fallback.find("required") != std::string::npos || mentions(row->fallback, read.fallback);
      if (!rangeOk) problem = "range '" + row->range + "', the reader's is " + read.min + " to " + read.max;
      if (!fallbackOk) problem += (problem.empty() ? "" : "; ") + std::string("default '") + row->fallback + "', the reader's is " + read.fallback;
    } else if (read.type == "flag") {
      if (!derived(row->fallback) && row->fallback.find(read.fallback) == std::string::npos) {
        problem = "default '" + row->fallback + "', the reader's is " + read.fallback;
      }
    } else if (read.type == "choice") {
      if (!derived(row->fallback) && row->fallback.find(read.fallback) == std::string::npos && row->fallback.find("required") == std::string::npos) {
        problem = "default '" + row->fallback + "', the reader's is " + read.fallback;
      }
      for (const std::string& name : choiceNames(read.choices)) {
        if (row->range.find("`" + name + "`") == std::string::npos && row->type.find("`" + name + "`") == std::string::npos &&
            row->range.find("see") == std::string::npos) {
          problem += (problem.empty() ? "" : "; ") + ("choice " + name + " missing from '" + row->range + "'");
        }
      }
    }
    if (problem.empty()) return "";
    why += "\n    line " + std::to_string(row->line) + ": " + problem;
  }
  return rows.empty() ? "\n    no row" : why;
}

TEST(ScenarioDocs, EveryKeyTheReadersReadIsDocumentedWithItsTypeDefaultAndRange) {
  const fs::path root = GNPLAB_SOURCE_DIR;
  const std::vector<DocRow> rows = docRows(root / "docs" / "scenarios.md");
  ASSERT_GT(rows.size(), 150u) << "docs/scenarios.md: the key tables were not found";

  KeyReadRecorder recorder;
  std::set<std::string> scenarios;
  for (const auto& e : fs::recursive_directory_iterator(root / "scenarios")) {
    if (e.path().extension() != ".yaml" || test::readFile(e.path()).find("format: gnplab-") != std::string::npos) continue;
    (void)loadScenario(e.path().string());
    scenarios.insert(e.path().string());
  }
  ASSERT_GT(scenarios.size(), 15u);
  ASSERT_GT(recorder.reads().size(), 150u);

  std::string report;
  std::set<std::string> reported;  // a key is read from every scenario that has it: named once
  for (const auto& [at, read] : recorder.reads()) {
    const std::string& path = read.path;
    if (scenarios.count(read.file) == 0 || kNarrowerInTheDocument.count(path) > 0) continue;  // another file's keys (a Q-table's)
    const std::string leaf = path.substr(path.rfind('.') + 1);
    std::vector<const DocRow*> candidates;
    for (const DocRow& row : rows) {
      if (row.key == leaf || row.key == path) candidates.push_back(&row);
    }
    if (const std::string why = undocumented(read, candidates); !why.empty() && reported.insert(path).second) {
      report += "\n  " + path + " (" + read.type + ", default " + read.fallback + (read.min.empty() ? "" : ", " + read.min + " to " + read.max) + "):" + why;
    }
  }
  EXPECT_TRUE(report.empty()) << "docs/scenarios.md does not document these keys as the readers read them:" << report;
}

}  // namespace
}  // namespace gnplab
