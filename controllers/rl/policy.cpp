#include "controllers/rl/policy.hpp"

#include <algorithm>
#include <cmath>

namespace gnplab {

int greedyAction(std::span<const double> q, Rng& rng) {
  const double best = *std::max_element(q.begin(), q.end());
  int ties = 0;
  for (double v : q) ties += v == best;
  auto pick = static_cast<int>(ties > 1 ? rng.below(static_cast<std::uint64_t>(ties)) : 0);
  for (std::size_t a = 0; a < q.size(); ++a) {
    if (q[a] == best && pick-- == 0) return static_cast<int>(a);
  }
  return 0;
}

int selectAction(std::span<const double> q, const PolicyConfig& policy, Rng& rng) {
  switch (policy.kind) {
    case PolicyKind::Greedy: return greedyAction(q, rng);
    case PolicyKind::EpsilonGreedy:
      if (rng.uniform01() < policy.epsilon) return static_cast<int>(rng.below(q.size()));
      return greedyAction(q, rng);
    case PolicyKind::Softmax: {
      const double best = *std::max_element(q.begin(), q.end());
      double total = 0.0;
      for (double v : q) total += std::exp((v - best) / policy.temperature);
      double u = rng.uniform01() * total;
      for (std::size_t a = 0; a < q.size(); ++a) {
        u -= std::exp((q[a] - best) / policy.temperature);
        if (u < 0.0) return static_cast<int>(a);
      }
      return static_cast<int>(q.size() - 1);
    }
  }
  return 0;
}

}  // namespace gnplab
