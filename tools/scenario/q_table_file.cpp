#include "tools/scenario/q_table_file.hpp"

#include "sim/number_text.hpp"
#include "tools/scenario/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace gnplab {

std::string qTableYaml(const QTableArtefact& t) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "gnplab-q-table";
  out << YAML::Key << "version" << YAML::Value << kQTableFormatVersion;
  out << YAML::Key << "algorithm" << YAML::Value << t.algorithm;
  if (t.stateVariables.size() == 1) {
    out << YAML::Key << "state_variable" << YAML::Value << t.stateVariables.front();
  } else {
    out << YAML::Key << "state_variables" << YAML::Value << YAML::Flow << t.stateVariables;
  }
  out << YAML::Key << "states" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& s : t.states) out << YAML::DoubleQuoted << s;
  out << YAML::EndSeq;
  out << YAML::Key << "actions_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double a : t.actionsDeg) out << numberText(a);
  out << YAML::EndSeq;
  out << YAML::Key << "q" << YAML::Comment("one row per state, one value per action") << YAML::Value << YAML::BeginSeq;
  const std::size_t actions = t.actionsDeg.size();
  for (std::size_t s = 0; s < t.states.size(); ++s) {
    out << YAML::Flow << YAML::BeginSeq;
    for (std::size_t a = 0; a < actions; ++a) out << numberText(t.q[s * actions + a]);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  if (!t.visits.empty()) {
    out << YAML::Key << "visits" << YAML::Comment("steps spent in each state while learning") << YAML::Value << YAML::Flow
        << t.visits;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<double> readQTable(const std::string& path, const FuzzyRlConfig& params, InputFile* read) {
  const ConfigNode root = ConfigNode::loadFile(path, read);
  requireFileFormat(root, "gnplab-q-table", kQTableFormatVersion, "Q-table");
  root.require("algorithm");
  const std::string algorithm = root.text("algorithm", "");
  if (algorithm != tdAlgorithmName(params.td.algorithm)) {
    root.fail("algorithm", "the table was learned by '" + algorithm + "', the controller uses '" +
                               std::string(tdAlgorithmName(params.td.algorithm)) + "'");
  }
  // One input: `state_variable: NAME`; several: `state_variables: [A, B, C]`, in state order.
  const FuzzyStateSpace space(params.state, params.stateAnd);
  const std::vector<std::string> expected = space.variableNames();
  const std::string key = root.has("state_variables") ? "state_variables" : "state_variable";
  root.require(key);
  std::vector<std::string> variables;
  if (key == "state_variable") {
    variables.push_back(root.text(key, ""));
  } else {
    for (const ConfigNode& v : root.sequence(key)) variables.push_back(v.asText());
  }
  if (variables != expected) {
    const auto join = [](const std::vector<std::string>& names) {
      std::string out;
      for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
      return out;
    };
    root.fail(key, "the table's states fuzzify " + join(variables) + ", the controller's " + join(expected));
  }
  const std::vector<ConfigNode> states = root.sequence("states");
  if (states.size() != static_cast<std::size_t>(space.size())) {
    root.fail("states", "the table has " + std::to_string(states.size()) + " states, the controller's state inputs have " +
                            std::to_string(space.size()) + " combinations of terms");
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string name = space.stateName(static_cast<int>(i));
    if (states[i].asText() != name) {
      states[i].failHere("state '" + messageText(states[i].asText()) + "' does not match the controller's state '" + name + "'");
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
  if (root.has("visits")) {  // what the table saw while it learned: checked, for the reader (not used by the controller)
    const std::vector<ConfigNode> visits = root.sequence("visits");
    if (visits.size() != states.size()) root.fail("visits", "expected one count per state");
    for (const ConfigNode& v : visits) {
      const double n = v.asNumber(0, 1e18);
      if (n != std::floor(n)) v.failHere("expected a whole number of steps");
    }
  }
  root.finish();
  return q;
}

}  // namespace gnplab
