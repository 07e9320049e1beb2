#pragma once
/// Action selection over one row of a Q-table, with a seeded generator.
#include <cstdint>
#include <span>

#include "sim/enum_names.hpp"
#include "sim/random.hpp"

namespace gnplab {

enum class PolicyKind {
  Greedy,         ///< always a best action (ties broken at random)
  EpsilonGreedy,  ///< a uniformly random action with probability ε, else greedy
  Softmax,        ///< P(a) ∝ exp(Q(a)/τ)
};
inline constexpr std::array<EnumName<PolicyKind>, 3> kPolicyNames{
    {{PolicyKind::Greedy, "greedy"}, {PolicyKind::EpsilonGreedy, "epsilon_greedy"}, {PolicyKind::Softmax, "softmax"}}};

struct PolicyConfig {
  PolicyKind kind = PolicyKind::EpsilonGreedy;
  double epsilon = 0.1;      ///< exploration rate (thesis §2.2, §3.3: 0.1)
  double temperature = 1.0;  ///< τ of softmax
};

/// A best action of a row; ties go to a random one among them.
int greedyAction(std::span<const double> q, Rng& rng);
/// The policy's action for a row.
int selectAction(std::span<const double> q, const PolicyConfig& policy, Rng& rng);

}  // namespace gnplab
