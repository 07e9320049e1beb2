#pragma once
/// Two objectives, NSGA-II's way (Deb et al. 2002): fitness maximised and size (nodes)
/// minimised. The population is sorted into fronts of mutually non-dominated individuals, and
/// within a front by crowding distance (the wider the gap to its neighbours, the better), so
/// that elitism and tournaments keep the whole front, small and large, instead of converging on
/// one point. Written here rather than taken from a library: it is some sixty lines on two
/// objectives, and its tie rules (index order) must be ours for a run to be reproducible.
#include <cstddef>
#include <span>
#include <vector>

namespace gnplab::evolution {

struct ParetoOrder {
  std::vector<std::size_t> order;  ///< indices, best first: front 0 first, then by crowding, then index
  std::vector<int> front;          ///< per index: its front, 0 the non-dominated
};

/// Whether (fitness a, size a) dominates (fitness b, size b): no worse in both, better in one.
constexpr bool dominates(double fa, int sa, double fb, int sb) { return fa >= fb && sa <= sb && (fa > fb || sa < sb); }

/// The order of `fitness.size()` individuals (a skipped one, fitness −∞, loses to every
/// individual of its size or smaller).
ParetoOrder paretoOrder(std::span<const double> fitness, std::span<const int> sizes);

}  // namespace gnplab::evolution
