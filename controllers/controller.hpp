#pragma once
/// The controller socket: everything that turns an Observation into a WheelCommand.
/// A GNP processing node holds a Controller, so any controller (a trained Fuzzy-RL, a future
/// algorithm) plugs into a graph unchanged.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/artefact.hpp"
#include "sim/observation.hpp"
#include "sim/transition.hpp"
#include "sim/wheel_command.hpp"

namespace gnplab {

class FuzzySystem;

/// What a controller carries from one training episode to the next: its learned values (a
/// Q-table, a GNP-RL individual's Q) and counts (state visits). A training run's checkpoint
/// saves it between episodes; a resumed run puts it back. reset(seed) restores the rest.
struct LearnedState {
  std::vector<double> values;
  std::vector<long> counts;
  bool operator==(const LearnedState&) const = default;
};

class Controller {
 public:
  virtual ~Controller() = default;

  /// Start an episode; all randomness of the controller derives from `seed`.
  virtual void reset(std::uint64_t seed) = 0;
  /// The command for this step.
  virtual WheelCommand act(const Observation& observation) = 0;
  /// Held-out testing from now on (true) or training (false): a controller whose policy differs
  /// between the two (a trained Fuzzy-RL node: greedy while evolving, ε-greedy in tests, thesis chapter 5)
  /// switches; the default ignores it.
  virtual void setTesting(bool /*testing*/) {}
  /// Online learning from the step just taken; the default learns nothing.
  virtual void learn(const Transition& /*transition*/) {}
  /// An independent copy (learned state included), so each thread owns its own.
  virtual std::unique_ptr<Controller> clone() const = 0;
  /// What it learned so far (empty: it learns nothing) and its restoration; restore throws
  /// std::invalid_argument when the state does not fit this controller.
  virtual LearnedState learnedState() const { return {}; }
  virtual void restoreLearnedState(const LearnedState& state) {
    if (!state.values.empty() || !state.counts.empty()) throw std::invalid_argument("a " + std::string(name()) + " controller learns nothing to restore");
  }
  /// The controller's type name as written in scenarios.
  virtual std::string_view name() const = 0;
  /// What it learned so far, to be saved (a learning Fuzzy-RL: its Q-table); none by default.
  virtual std::vector<Artefact> artefacts() const { return {}; }
  /// A controller made of parts (a GNP's nodes) reports which part set the last command, for
  /// the node log: how many parts it has (0: none), the part in charge (−1: none yet) and
  /// each part's name ("P7 turn_left").
  virtual int partCount() const { return 0; }
  virtual int partInCharge() const { return -1; }
  /// Whether the last step passed with no part acting (a GNP judgment cycle that hit its
  /// limit): the node log files it as its own kind, not as the part in charge's.
  virtual bool stepPassed() const { return false; }
  virtual std::string partName(int /*part*/) const { return {}; }
  /// Whether anything since reset() may have drawn a random number, so that the episode may
  /// depend on the seed; a controller that does not know says yes (the default).
  virtual bool usedRandomness() const { return true; }
  /// The fuzzy systems it evaluates (for export to fuzzylite); none by default.
  virtual std::vector<const FuzzySystem*> fuzzySystems() const { return {}; }
};

}  // namespace gnplab
