#include "controllers/fuzzy/linguistic_variable.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace gnplab {

LinguisticVariable::LinguisticVariable(std::string name, double min, double max, std::vector<FuzzyTerm> terms)
    : m_name(std::move(name)), m_min(min), m_max(max), m_terms(std::move(terms)) {
  if (!(min < max)) throw std::invalid_argument("variable '" + m_name + "': the range needs min < max");
  if (m_terms.empty()) throw std::invalid_argument("variable '" + m_name + "': needs at least one term");
  if (m_terms.size() > kMaxTerms) {
    throw std::invalid_argument("variable '" + m_name + "': at most " + std::to_string(kMaxTerms) + " terms");
  }
  for (std::size_t i = 0; i < m_terms.size(); ++i) {
    if (const std::string_view p = m_terms[i].membership.problem(); !p.empty()) {
      throw std::invalid_argument("variable '" + m_name + "', term '" + m_terms[i].name + "': " + std::string(p));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (m_terms[j].name == m_terms[i].name) {
        throw std::invalid_argument("variable '" + m_name + "': term '" + m_terms[i].name + "' is defined twice");
      }
    }
  }
}

std::optional<int> LinguisticVariable::termIndex(std::string_view name) const {
  for (std::size_t i = 0; i < m_terms.size(); ++i) {
    if (m_terms[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

int LinguisticVariable::strongestTerm(double x) const {
  std::array<double, kMaxTerms> degrees;
  return strongestTerm(x, degrees);
}

int LinguisticVariable::strongestTerm(double x, std::span<double> out) const {
  fuzzify(x, out);
  std::size_t best = 0;
  for (std::size_t i = 1; i < m_terms.size(); ++i) {
    if (out[i] > out[best]) best = i;
  }
  return static_cast<int>(best);
}

std::optional<double> LinguisticVariable::uncoveredPoint() const {
  // The breakpoints of the piecewise-linear shapes, the midpoints between them, and a uniform
  // grid: a Gaussian is positive everywhere only in exact arithmetic (sigma 0.001 gives degree
  // 0 beyond |x − c| ≈ 0.04), so it is sampled like any other shape.
  constexpr int kGridIntervals = 4096;
  std::vector<double> points{m_min, m_max};
  for (const FuzzyTerm& t : m_terms) {
    for (int i = 0; i < shapeArity(t.membership.shape); ++i) {
      const double p = t.membership.p[static_cast<std::size_t>(i)];
      if (p > m_min && p < m_max) points.push_back(p);
    }
  }
  std::sort(points.begin(), points.end());
  const std::size_t n = points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) points.push_back(0.5 * (points[i] + points[i + 1]));
  for (int i = 1; i < kGridIntervals; ++i) points.push_back(m_min + (m_max - m_min) * i / kGridIntervals);
  for (double x : points) {
    const bool covered = std::any_of(m_terms.begin(), m_terms.end(), [x](const FuzzyTerm& t) { return t.membership.degree(x) > 0.0; });
    if (!covered) return x;
  }
  return std::nullopt;
}

}  // namespace gnplab
