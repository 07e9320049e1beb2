#pragma once
/// A fuzzy inference system with singleton outputs (zero-order Takagi–Sugeno):
/// fuzzification → rule firing (AND by minimum or product, times the rule weight) →
/// centre of mass of the singletons, output = Σ mᵢ·xᵢ / Σ mᵢ (thesis §2.1, §3.2, Eq. 3).
/// Evaluation allocates nothing.
#include <array>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "controllers/fuzzy/linguistic_variable.hpp"
#include "sim/enum_names.hpp"

namespace gnplab {

enum class FuzzyAnd { Minimum, Product };
inline constexpr std::array<EnumName<FuzzyAnd>, 2> kFuzzyAndNames{{{FuzzyAnd::Minimum, "min"}, {FuzzyAnd::Product, "product"}}};

/// A named singleton output value.
struct Singleton {
  std::string name;
  double value = 0.0;
};

/// The output: named singletons and the value given when no rule fires.
struct SingletonOutput {
  std::string name;
  std::vector<Singleton> terms;
  double defaultValue = 0.0;

  std::optional<int> termIndex(std::string_view termName) const;
};

/// One rule: a term index per input (kAny = the input does not take part), an output term.
struct FuzzyRule {
  static constexpr int kAny = -1;
  std::array<int, 3> terms{kAny, kAny, kAny};
  int output = 0;
  double weight = 1.0;
};

class FuzzySystem {
 public:
  static constexpr int kMaxInputs = 3;

  /// Throws std::invalid_argument if a rule names a term or output that does not exist,
  /// a rule has no antecedent, or there are no inputs / more than kMaxInputs.
  FuzzySystem(std::string name, std::vector<LinguisticVariable> inputs, SingletonOutput output,
              std::vector<FuzzyRule> rules, FuzzyAnd andMethod = FuzzyAnd::Minimum);

  /// The crisp output for one value per input (in input order).
  double evaluate(std::span<const double> inputs) const;
  double evaluate(std::initializer_list<double> inputs) const { return evaluate(std::span(inputs.begin(), inputs.size())); }

  const std::string& name() const { return m_name; }
  const std::vector<LinguisticVariable>& inputs() const { return m_inputs; }
  const SingletonOutput& output() const { return m_output; }
  const std::vector<FuzzyRule>& rules() const { return m_rules; }
  FuzzyAnd andMethod() const { return m_and; }

 private:
  std::string m_name;
  std::vector<LinguisticVariable> m_inputs;
  SingletonOutput m_output;
  std::vector<FuzzyRule> m_rules;
  std::vector<double> m_ruleValues;  ///< singleton value of each rule's output term
  FuzzyAnd m_and;
  /// When every rule names a term of every input and no two share a cell: the rule of each
  /// cell (row-major, −1 = none), so evaluation visits only cells whose terms all fire.
  std::vector<int> m_cellRule;
  std::array<std::size_t, kMaxInputs> m_stride{};

  double evaluateDense(std::span<const double> x) const;
};

/// The rules of a fuzzy associative memory: one output term per cell of the table over
/// every input's terms, in row-major order (the last input varies fastest); a cell of
/// FuzzyRule::kAny has no rule. Throws std::invalid_argument if the cell count is wrong.
std::vector<FuzzyRule> rulesFromTable(const std::vector<LinguisticVariable>& inputs, std::span<const int> cells);

}  // namespace gnplab
