#pragma once
/// GNP individuals as files (versioned YAML): every node with its kind, its sub-nodes'
/// functions (checked against the node list on loading), their connections and values.
/// A processing node that runs a controller names it by type; the controller itself comes
/// from the scenario's node list (which names its files), never from the individual.
#include <optional>
#include <string>

#include "controllers/gnp/individual.hpp"
#include "tools/scenario/input_file.hpp"

namespace gnplab {

inline constexpr int kGnpIndividualFormatVersion = 1;

/// The individual as YAML; `fitness` is recorded for the reader (not read back).
std::string gnpIndividualYaml(const gnp::Individual& individual, const gnp::NodeLibrary& library,
                              std::optional<double> fitness = std::nullopt);

/// Read an individual for `library`; throws ConfigError (file:line:column) when the file is
/// not one, or was evolved with a different node list.
gnp::Individual readGnpIndividual(const std::string& path, const gnp::NodeLibrary& library, InputFile* read = nullptr);

}  // namespace gnplab
