#include "evolution/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace gnplab::evolution {

ParetoOrder paretoOrder(std::span<const double> fitness, std::span<const int> sizes) {
  const std::size_t n = fitness.size();
  if (sizes.size() != n) throw std::invalid_argument("one size per individual");
  ParetoOrder out;
  out.front.assign(n, -1);
  // Fast non-dominated sort: who each dominates, and how many dominate each.
  std::vector<std::vector<std::size_t>> dominated(n);
  std::vector<int> dominators(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (dominates(fitness[i], sizes[i], fitness[j], sizes[j])) {
        dominated[i].push_back(j);
        ++dominators[j];
      } else if (dominates(fitness[j], sizes[j], fitness[i], sizes[i])) {
        dominated[j].push_back(i);
        ++dominators[i];
      }
    }
  }
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i) {
    if (dominators[i] == 0) current.push_back(i);
  }
  std::vector<double> crowding(n, 0.0);
  for (int f = 0; !current.empty(); ++f) {
    for (std::size_t i : current) out.front[i] = f;
    // Crowding distance over both objectives, each normalised by its range in the front; the
    // extremes of each get infinity. Individuals equal in both share a point: distance 0 apart.
    const auto crowd = [&](auto key) {
      std::vector<std::size_t> sorted = current;
      std::stable_sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
      const double range = key(sorted.back()) - key(sorted.front());
      crowding[sorted.front()] = crowding[sorted.back()] = std::numeric_limits<double>::infinity();
      if (!(range > 0) || !std::isfinite(range)) return;
      for (std::size_t k = 1; k + 1 < sorted.size(); ++k) crowding[sorted[k]] += (key(sorted[k + 1]) - key(sorted[k - 1])) / range;
    };
    crowd([&](std::size_t i) { return fitness[i]; });
    crowd([&](std::size_t i) { return static_cast<double>(sizes[i]); });
    std::vector<std::size_t> next;
    for (std::size_t i : current) {
      for (std::size_t j : dominated[i]) {
        if (--dominators[j] == 0) next.push_back(j);
      }
    }
    std::sort(next.begin(), next.end());
    current = std::move(next);
  }
  out.order.resize(n);
  std::iota(out.order.begin(), out.order.end(), std::size_t{0});
  std::stable_sort(out.order.begin(), out.order.end(), [&](std::size_t a, std::size_t b) {
    if (out.front[a] != out.front[b]) return out.front[a] < out.front[b];
    return crowding[a] > crowding[b];
  });
  return out;
}

}  // namespace gnplab::evolution
