#pragma once
/// Fuzzy systems written in scenario YAML (thesis §2.1, §3.2): input variables with their terms,
/// singleton outputs, and a rule table (a fuzzy associative memory) and/or text rules.
#include <string>

#include "controllers/fuzzy/fuzzy_system.hpp"
#include "sim/observation_source.hpp"
#include "tools/scenario/config_node.hpp"

namespace gnplab {

/// Read a fuzzy system from a mapping; every problem is a located ConfigError.
///
///   and: min                      # or product
///   inputs:
///     - name: ball_angle_deg
///       range: [-180, 180]
///       terms:
///         - {name: NL, shape: left_shoulder, points: [-90, -45]}
///   output:
///     name: turn_deg
///     default: 0                  # when no rule fires
///     terms: {Very Sharp Left: 25, Zero: 0}
///   table:                        # nested by input order; the last input is a list
///     NL: [Very Sharp Left, ...]  # "-" = no rule in that cell
///   rules:
///     - if ball_angle_deg is NL and ball_distance_cm is NEAR then turn_deg is Zero with 0.5
FuzzySystem readFuzzySystem(const ConfigNode& node, const std::string& name);

/// One linguistic variable: {name, range: [min, max], terms: [{name, shape, points}]}.
LinguisticVariable readLinguisticVariable(const ConfigNode& node);

/// The observation quantity `name` (read at `key` of `node`); a located error naming `role`
/// and the valid names if it is none.
ObservationSource observationSourceAt(const ConfigNode& node, std::string_view key, const std::string& name, std::string_view role);

}  // namespace gnplab
