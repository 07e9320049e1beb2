#pragma once
/// A linguistic variable: a named input with a range and named fuzzy terms.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/fuzzy/membership.hpp"

namespace gnplab {

struct FuzzyTerm {
  std::string name;
  Membership membership;
};

class LinguisticVariable {
 public:
  static constexpr int kMaxTerms = 16;

  /// Throws std::invalid_argument on an empty or inverted range, no terms, more than
  /// kMaxTerms terms, a duplicate name or invalid membership parameters.
  LinguisticVariable(std::string name, double min, double max, std::vector<FuzzyTerm> terms);

  const std::string& name() const { return m_name; }
  double min() const { return m_min; }
  double max() const { return m_max; }
  const std::vector<FuzzyTerm>& terms() const { return m_terms; }
  int size() const { return static_cast<int>(m_terms.size()); }

  /// The index of a term by name.
  std::optional<int> termIndex(std::string_view name) const;
  /// Degrees of every term at x into out[0 .. size()).
  void fuzzify(double x, std::span<double> out) const {
    for (std::size_t i = 0; i < m_terms.size(); ++i) out[i] = m_terms[i].membership.degree(x);
  }
  /// The term of largest degree at x (ties: the first).
  int strongestTerm(double x) const;
  /// The same, also leaving every term's degree in out[0 .. size()).
  int strongestTerm(double x, std::span<double> out) const;
  /// A point of [min, max] where every term has degree 0, if there is one. Exact for
  /// piecewise-linear terms: it checks every breakpoint and every midpoint between them.
  std::optional<double> uncoveredPoint() const;

 private:
  std::string m_name;
  double m_min, m_max;
  std::vector<FuzzyTerm> m_terms;
};

}  // namespace gnplab
