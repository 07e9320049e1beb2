#pragma once
/// The controller registry: scenario name → reader → factory, one entry per controller kind
/// (the table pattern of kObservationSources). A reader may read a nested controller spec
/// through the registry it is given, so any controller can sit inside another (a GNP
/// processing node that runs a trained Fuzzy-RL), to any depth.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/controller.hpp"
#include "controllers/gnp/gnp_controller.hpp"
#include "sim/field.hpp"
#include "tools/scenario/input_file.hpp"

namespace gnplab {

class ConfigNode;
class ControllerRegistry;

/// What a controller reader needs besides its YAML mapping.
struct ControllerContext {
  const ControllerRegistry& registry;  ///< reads nested controller specs
  Field field;                         ///< the pitch and robot: wheel separation, speed limit
  std::string sourcePath;              ///< the scenario file; relative paths start from its folder
  std::vector<InputFile>* inputs;      ///< every other file a reader reads is added here (Scenario::inputs)
};

/// A controller as a scenario describes it: a recipe for fresh, identical controllers.
struct ControllerConfig {
  std::string type;                                   ///< its registry name
  std::function<std::unique_ptr<Controller>()> make;  ///< a new controller in its initial state
  /// A GNP controller's node list and learning settings: what evolution varies the individuals
  /// of (set by the gnp reader only).
  std::shared_ptr<const gnp::GnpConfig> gnp;
};

/// A controller kind: its name in scenarios, a one-line summary and the reader of its mapping.
/// The reader reads every key but `type` and need not call finish().
struct ControllerKind {
  std::string_view name;
  std::string_view summary;
  std::function<ControllerConfig(const ConfigNode&, const ControllerContext&)> read;
};

class ControllerRegistry {
 public:
  /// The kinds gnplab ships: constant, chase, fuzzy, fuzzy_rl, gnp.
  static ControllerRegistry builtin();

  /// Add a kind; throws std::invalid_argument if its name is taken.
  void add(ControllerKind kind);
  /// Read a controller spec: `type` (default `defaultType`) picks the kind, its reader reads
  /// the rest, unknown keys are rejected. Throws ConfigError.
  ControllerConfig read(const ConfigNode& node, const ControllerContext& context, std::string_view defaultType = "chase") const;
  const std::vector<ControllerKind>& kinds() const { return m_kinds; }

 private:
  std::vector<ControllerKind> m_kinds;
};

/// The shipped registry, built once (immutable).
const ControllerRegistry& builtinControllers();

}  // namespace gnplab
