#include "controllers/fuzzy/fuzzy_system.hpp"

#include <algorithm>
#include <stdexcept>

namespace gnplab {

std::optional<int> SingletonOutput::termIndex(std::string_view termName) const {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (terms[i].name == termName) return static_cast<int>(i);
  }
  return std::nullopt;
}

FuzzySystem::FuzzySystem(std::string name, std::vector<LinguisticVariable> inputs, SingletonOutput output,
                         std::vector<FuzzyRule> rules, FuzzyAnd andMethod)
    : m_name(std::move(name)), m_inputs(std::move(inputs)), m_output(std::move(output)), m_rules(std::move(rules)),
      m_and(andMethod) {
  const auto fail = [&](const std::string& what) { throw std::invalid_argument("fuzzy system '" + m_name + "': " + what); };
  if (m_inputs.empty() || m_inputs.size() > kMaxInputs) fail("needs 1 to 3 inputs");
  if (m_output.terms.empty()) fail("the output needs at least one term");
  m_ruleValues.reserve(m_rules.size());
  for (std::size_t r = 0; r < m_rules.size(); ++r) {
    const FuzzyRule& rule = m_rules[r];
    bool any = false;
    for (std::size_t i = 0; i < kMaxInputs; ++i) {
      const int t = rule.terms[i];
      if (t == FuzzyRule::kAny) continue;
      if (i >= m_inputs.size() || t < 0 || t >= m_inputs[i].size()) fail("rule " + std::to_string(r + 1) + " names a missing term");
      any = true;
    }
    if (!any) fail("rule " + std::to_string(r + 1) + " has no antecedent");
    if (rule.output < 0 || rule.output >= static_cast<int>(m_output.terms.size())) {
      fail("rule " + std::to_string(r + 1) + " names a missing output term");
    }
    if (!(rule.weight >= 0.0 && rule.weight <= 1.0)) fail("rule " + std::to_string(r + 1) + ": weight must be in [0, 1]");
    m_ruleValues.push_back(m_output.terms[static_cast<std::size_t>(rule.output)].value);
  }

  std::size_t cells = 1;
  for (std::size_t i = m_inputs.size(); i-- > 0;) {
    m_stride[i] = cells;
    cells *= static_cast<std::size_t>(m_inputs[i].size());
  }
  m_cellRule.assign(cells, -1);
  for (std::size_t r = 0; r < m_rules.size(); ++r) {
    std::size_t cell = 0;
    bool full = true;
    for (std::size_t i = 0; i < m_inputs.size(); ++i) {
      full = full && m_rules[r].terms[i] != FuzzyRule::kAny;
      cell += static_cast<std::size_t>(std::max(0, m_rules[r].terms[i])) * m_stride[i];
    }
    if (!full || m_cellRule[cell] >= 0) {
      m_cellRule.clear();  // the general rule loop serves
      break;
    }
    m_cellRule[cell] = static_cast<int>(r);
  }
}

double FuzzySystem::evaluateDense(std::span<const double> x) const {
  // The terms of each input that fire, then every combination of them: with overlapping
  // neighbours that is 2^inputs cells instead of every rule of the table.
  std::array<std::array<int, LinguisticVariable::kMaxTerms>, kMaxInputs> term;
  std::array<std::array<double, LinguisticVariable::kMaxTerms>, kMaxInputs> degree;
  std::array<int, kMaxInputs> count{};
  const std::size_t n = m_inputs.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& terms = m_inputs[i].terms();
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const double d = terms[t].membership.degree(x[i]);
      if (d > 0.0) {
        term[i][static_cast<std::size_t>(count[i])] = static_cast<int>(t);
        degree[i][static_cast<std::size_t>(count[i]++)] = d;
      }
    }
    if (count[i] == 0) return m_output.defaultValue;
  }
  double num = 0.0, den = 0.0;
  std::array<int, kMaxInputs> k{};
  while (true) {
    std::size_t cell = 0;
    double m = 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(k[i]);
      cell += static_cast<std::size_t>(term[i][j]) * m_stride[i];
      m = m_and == FuzzyAnd::Minimum ? std::min(m, degree[i][j]) : m * degree[i][j];
    }
    if (const int r = m_cellRule[cell]; r >= 0) {
      m *= m_rules[static_cast<std::size_t>(r)].weight;
      num += m * m_ruleValues[static_cast<std::size_t>(r)];
      den += m;
    }
    std::size_t i = n;  // odometer, last input fastest: the order of the rule table
    while (i-- > 0) {
      if (++k[i] < count[i]) break;
      k[i] = 0;
    }
    if (i == static_cast<std::size_t>(-1)) break;
  }
  return den > 0.0 ? num / den : m_output.defaultValue;
}

double FuzzySystem::evaluate(std::span<const double> x) const {
  if (!m_cellRule.empty() && x.size() >= m_inputs.size()) return evaluateDense(x);
  std::array<std::array<double, LinguisticVariable::kMaxTerms>, kMaxInputs> degrees;
  const std::size_t n = std::min(x.size(), m_inputs.size());
  for (std::size_t i = 0; i < n; ++i) m_inputs[i].fuzzify(x[i], degrees[i]);
  double num = 0.0, den = 0.0;
  for (std::size_t r = 0; r < m_rules.size(); ++r) {
    const FuzzyRule& rule = m_rules[r];
    double m = 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const int t = rule.terms[i];
      if (t == FuzzyRule::kAny) continue;
      const double d = degrees[i][static_cast<std::size_t>(t)];
      m = m_and == FuzzyAnd::Minimum ? std::min(m, d) : m * d;
    }
    m *= rule.weight;
    num += m * m_ruleValues[r];
    den += m;
  }
  return den > 0.0 ? num / den : m_output.defaultValue;
}

std::vector<FuzzyRule> rulesFromTable(const std::vector<LinguisticVariable>& inputs, std::span<const int> cells) {
  if (inputs.empty() || inputs.size() > FuzzySystem::kMaxInputs) throw std::invalid_argument("a rule table needs 1 to 3 inputs");
  std::size_t count = 1;
  for (const auto& v : inputs) count *= static_cast<std::size_t>(v.size());
  if (cells.size() != count) {
    throw std::invalid_argument("a rule table over these inputs has " + std::to_string(count) + " cells, got " +
                                std::to_string(cells.size()));
  }
  std::vector<FuzzyRule> rules;
  for (std::size_t c = 0; c < count; ++c) {
    if (cells[c] == FuzzyRule::kAny) continue;
    FuzzyRule rule;
    std::size_t rest = c;
    for (std::size_t i = inputs.size(); i-- > 0;) {
      const auto size = static_cast<std::size_t>(inputs[i].size());
      rule.terms[i] = static_cast<int>(rest % size);
      rest /= size;
    }
    rule.output = cells[c];
    rules.push_back(rule);
  }
  return rules;
}

}  // namespace gnplab
