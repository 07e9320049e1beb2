#include "controllers/fuzzy/fll_export.hpp"

#include <algorithm>
#include <cctype>

#include "sim/number_text.hpp"

namespace gnplab {

std::string fllIdentifier(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), '_');
  return out;
}

namespace {

std::string num(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

std::string fllTerm(const FuzzyTerm& t) {
  const auto& p = t.membership.p;
  const std::string name = "  term: " + fllIdentifier(t.name) + " ";
  switch (t.membership.shape) {
    case MembershipShape::Triangle: return name + "Triangle " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]);
    case MembershipShape::Trapezoid:
      return name + "Trapezoid " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " " + num(p[3]);
    case MembershipShape::LeftShoulder: return name + "Ramp " + num(p[1]) + " " + num(p[0]);  // falling ramp
    case MembershipShape::RightShoulder: return name + "Ramp " + num(p[0]) + " " + num(p[1]);
    case MembershipShape::Gaussian: return name + "Gaussian " + num(p[0]) + " " + num(p[1]);
  }
  return name;
}

}  // namespace

std::string toFll(const FuzzySystem& system) {
  std::string out = "Engine: " + fllIdentifier(system.name()) + "\n";
  for (const LinguisticVariable& v : system.inputs()) {
    out += "InputVariable: " + fllIdentifier(v.name()) + "\n  enabled: true\n  range: " + num(v.min()) + " " + num(v.max()) +
           "\n  lock-range: false\n";
    for (const FuzzyTerm& t : v.terms()) out += fllTerm(t) + "\n";
  }
  const SingletonOutput& o = system.output();
  double lo = o.terms.front().value, hi = lo;
  for (const Singleton& s : o.terms) lo = std::min(lo, s.value), hi = std::max(hi, s.value);
  if (lo == hi) hi = lo + 1.0;
  out += "OutputVariable: " + fllIdentifier(o.name) + "\n  enabled: true\n  range: " + num(lo) + " " + num(hi) +
         "\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: " +
         num(o.defaultValue) + "\n  lock-previous: false\n";
  for (const Singleton& s : o.terms) out += "  term: " + fllIdentifier(s.name) + " Constant " + num(s.value) + "\n";
  out += "RuleBlock: rules\n  enabled: true\n  conjunction: ";
  out += system.andMethod() == FuzzyAnd::Minimum ? "Minimum" : "AlgebraicProduct";
  out += "\n  disjunction: none\n  implication: none\n  activation: General\n";
  for (const FuzzyRule& r : system.rules()) {
    out += "  rule: if ";
    bool first = true;
    for (std::size_t i = 0; i < system.inputs().size(); ++i) {
      if (r.terms[i] == FuzzyRule::kAny) continue;
      const LinguisticVariable& v = system.inputs()[i];
      out += (first ? "" : " and ") + fllIdentifier(v.name()) + " is " +
             fllIdentifier(v.terms()[static_cast<std::size_t>(r.terms[i])].name);
      first = false;
    }
    out += " then " + fllIdentifier(o.name) + " is " + fllIdentifier(o.terms[static_cast<std::size_t>(r.output)].name);
    if (r.weight != 1.0) out += " with " + num(r.weight);
    out += "\n";
  }
  return out;
}

}  // namespace gnplab
