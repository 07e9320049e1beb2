#pragma once
/// Sparse eligibility traces over a table of n entries: only entries whose trace is above a
/// cut-off are kept and visited, so an update costs O(active) instead of O(table) — the
/// same result as the thesis's whole-table sweep (exactly so with a cut-off of 0), and no
/// decaying value ever drifts into denormal numbers.
#include <cstddef>
#include <vector>

#include "sim/enum_names.hpp"

namespace gnplab {

enum class TraceKind {
  Accumulating,  ///< e += 1 on a visit (the thesis's Pseudo code 5)
  Replacing,     ///< e = 1 on a visit
};
inline constexpr std::array<EnumName<TraceKind>, 2> kTraceKindNames{
    {{TraceKind::Accumulating, "accumulating"}, {TraceKind::Replacing, "replacing"}}};

class EligibilityTraces {
 public:
  EligibilityTraces(std::size_t size, TraceKind kind, double cutoff);

  /// Mark a visit of entry i.
  void visit(std::size_t i);
  /// For every active entry: table[i] += step · e(i), then e(i) ·= decay; entries that fall
  /// below the cut-off are dropped.
  void applyAndDecay(std::vector<double>& table, double step, double decay);
  /// All traces to zero (episode start, or Watkins's cut after an exploratory action).
  void clear();

  double value(std::size_t i) const { return m_trace[i]; }
  std::size_t activeCount() const { return m_active.size(); }

 private:
  TraceKind m_kind;
  double m_cutoff;
  std::vector<double> m_trace;          ///< dense values, zero where inactive
  std::vector<std::size_t> m_active;    ///< indices with a non-zero trace
  std::vector<unsigned char> m_isActive;
};

}  // namespace gnplab
