#include "controllers/rl/eligibility_traces.hpp"

namespace gnplab {

EligibilityTraces::EligibilityTraces(std::size_t size, TraceKind kind, double cutoff)
    : m_kind(kind), m_cutoff(cutoff), m_trace(size, 0.0), m_isActive(size, 0) {
  m_active.reserve(size);
}

void EligibilityTraces::visit(std::size_t i) {
  if (!m_isActive[i]) {
    m_isActive[i] = 1;
    m_active.push_back(i);  // never beyond the reserved size: no allocation
  }
  m_trace[i] = m_kind == TraceKind::Accumulating ? m_trace[i] + 1.0 : 1.0;
}

void EligibilityTraces::applyAndDecay(std::vector<double>& table, double step, double decay) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < m_active.size(); ++k) {
    const std::size_t i = m_active[k];
    table[i] += step * m_trace[i];
    m_trace[i] *= decay;
    if (m_trace[i] > m_cutoff) {
      m_active[kept++] = i;
    } else {
      m_trace[i] = 0.0;
      m_isActive[i] = 0;
    }
  }
  m_active.resize(kept);
}

void EligibilityTraces::clear() {
  for (std::size_t i : m_active) {
    m_trace[i] = 0.0;
    m_isActive[i] = 0;
  }
  m_active.clear();
}

}  // namespace gnplab
