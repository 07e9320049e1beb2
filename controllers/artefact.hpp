#pragma once
/// What a controller learned, reported through its own interface so that the scenario layer
/// can save it without knowing the controller's type.
#include <string>
#include <variant>
#include <vector>

namespace gnplab {

/// A learned Q-table (tools/scenario/q_table_file.hpp writes it as gnplab-q-table YAML).
struct QTableArtefact {
  std::string algorithm;            ///< the TD algorithm's scenario name
  std::vector<std::string> stateVariables;  ///< the observation quantities the states fuzzify
  std::vector<std::string> states;  ///< each state's term names ("NEAR.PL.ZE"), one row each
  std::vector<double> actionsDeg;   ///< heading change of each action, one column each
  std::vector<double> q;            ///< row-major: q[state · actions + action]
  std::vector<long> visits;         ///< steps spent in each state (as the main state) while learning
};

/// One learned thing: `name` is its file's stem in the output folder ("q_table"); a nested
/// controller's artefacts are prefixed with the path of the node that holds it.
struct Artefact {
  std::string name;
  std::variant<QTableArtefact> content;
};

}  // namespace gnplab
