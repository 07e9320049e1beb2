#include "tools/gnplab/q_table_file.hpp"

#include "sim/number_text.hpp"
#include "tools/gnplab/config_node.hpp"

namespace gnplab {

namespace {

std::string yamlList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

std::string yamlNumbers(std::span<const double> values) {
  std::vector<std::string> items;
  for (double v : values) {
    std::string s;
    appendNumber(s, v);
    items.push_back(s);
  }
  return yamlList(items);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string qTableYaml(const FuzzyRlController& controller) {
  const FuzzyRlParams& p = controller.params();
  const TdLearner& l = controller.learner();
  std::vector<std::string> states;
  for (const FuzzyTerm& t : p.state->terms()) states.push_back(quoted(t.name));
  std::string out = "format: gnplab-q-table\nversion: " + std::to_string(kQTableFormatVersion) + "\n";
  out += "algorithm: " + std::string(tdAlgorithmName(p.td.algorithm)) + "\n";
  out += "state_variable: " + quoted(p.state->name()) + "\n";
  out += "states: " + yamlList(states) + "\n";
  out += "actions_deg: " + yamlNumbers(p.actionsDeg) + "\n";
  out += "q:\n";
  for (int s = 0; s < l.states(); ++s) out += "  - " + yamlNumbers(l.row(s)) + "\n";
  return out;
}

std::vector<double> readQTable(const std::string& path, const FuzzyRlParams& params) {
  const ConfigNode root = ConfigNode::loadFile(path);
  root.require("format");
  if (root.text("format", "") != "gnplab-q-table") root.fail("format", "expected 'gnplab-q-table'");
  root.require("version");
  if (root.integer("version", 0, 0, 1000) != kQTableFormatVersion) {
    root.fail("version", "this gnplab reads Q-table version " + std::to_string(kQTableFormatVersion));
  }
  (void)root.text("algorithm", "");       // informational: read so that finish() accepts them
  (void)root.text("state_variable", "");
  const std::vector<ConfigNode> states = root.sequence("states");
  if (states.size() != static_cast<std::size_t>(params.state->size())) {
    root.fail("states", "the table has " + std::to_string(states.size()) + " states, the controller's state variable has " +
                            std::to_string(params.state->size()) + " terms");
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].asText() != params.state->terms()[i].name) {
      states[i].failHere("state '" + states[i].asText() + "' does not match the controller's term '" +
                         params.state->terms()[i].name + "'");
    }
  }
  const std::vector<ConfigNode> actions = root.sequence("actions_deg");
  if (actions.size() != params.actionsDeg.size()) root.fail("actions_deg", "the number of actions differs from the controller's");
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i].asNumber(-360, 360) != params.actionsDeg[i]) actions[i].failHere("differs from the controller's action");
  }
  std::vector<double> q;
  const std::vector<ConfigNode> rows = root.sequence("q");
  if (rows.size() != states.size()) root.fail("q", "expected one row per state");
  for (const ConfigNode& row : rows) {
    const std::vector<ConfigNode> values = row.items();
    if (values.size() != actions.size()) row.failHere("expected one value per action");
    for (const ConfigNode& v : values) q.push_back(v.asNumber(-1e300, 1e300));
  }
  root.finish();
  return q;
}

}  // namespace gnplab
