#pragma once
/// Trained Q-tables as versioned YAML, so a trained Fuzzy-RL loads into a later scenario:
///
///   format: gnplab-q-table
///   version: 1
///   algorithm: sarsa_lambda
///   state_variable: ball_angle_deg
///   states: [NL, NM, NS, ZE, PS, PM, PL]
///   actions_deg: [0, 1, -1, 5, -5, 25, -25]
///   q:                  # one row per state, one value per action
///     - [0.5, ...]
#include <string>
#include <vector>

#include "tools/scenario/input_file.hpp"

#include "controllers/artefact.hpp"
#include "controllers/fuzzy_rl_controller.hpp"

namespace gnplab {

inline constexpr int kQTableFormatVersion = 1;

/// A learned table as YAML text (numbers round-trip exactly).
std::string qTableYaml(const QTableArtefact& table);

/// Read a table for a controller with these parameters: the algorithm, state variable, states
/// and actions must match. Throws ConfigError (file:line:column) on a missing file, a wrong
/// format or version, or a mismatch.
std::vector<double> readQTable(const std::string& path, const FuzzyRlConfig& params, InputFile* read = nullptr);

}  // namespace gnplab
