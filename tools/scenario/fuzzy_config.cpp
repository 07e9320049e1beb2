#include "tools/scenario/fuzzy_config.hpp"

#include "sim/number_text.hpp"

#include <stdexcept>

namespace gnplab {

namespace {

constexpr double kHuge = 1e12;

MembershipShape readShape(const ConfigNode& n) { return n.choice("shape", MembershipShape::Triangle, kMembershipShapeNames); }

LinguisticVariable readVariableNode(const ConfigNode& n) {
  if (!n.isMap()) n.failHere("expected a mapping with name, range and terms");
  n.require("name");
  const std::string name = n.text("name", "");
  const std::vector<ConfigNode> range = n.sequence("range");
  if (range.size() != 2) n.fail("range", "expected [min, max]");
  const double lo = range[0].asNumber(-kHuge, kHuge), hi = range[1].asNumber(-kHuge, kHuge);
  if (!(lo < hi)) n.fail("range", "expected min < max");
  std::vector<FuzzyTerm> terms;
  const std::vector<ConfigNode> termNodes = n.sequence("terms");
  if (termNodes.empty()) n.fail("terms", "expected a list of terms");
  if (termNodes.size() > LinguisticVariable::kMaxTerms) {
    n.fail("terms", "at most " + std::to_string(LinguisticVariable::kMaxTerms) + " terms");
  }
  for (const ConfigNode& t : termNodes) {
    if (!t.isMap()) t.failHere("expected {name: ..., shape: ..., points: [...]}");
    t.require("name");
    FuzzyTerm term{t.text("name", ""), {}};
    term.membership.shape = readShape(t);
    const std::vector<ConfigNode> points = t.sequence("points");
    const int arity = shapeArity(term.membership.shape);
    if (static_cast<int>(points.size()) != arity) {
      t.fail("points", "a " + std::string(shapeName(term.membership.shape)) + " takes " + std::to_string(arity) + " points");
    }
    for (int i = 0; i < arity; ++i) term.membership.p[static_cast<std::size_t>(i)] = points[static_cast<std::size_t>(i)].asNumber(-kHuge, kHuge);
    if (const std::string_view problem = term.membership.problem(); !problem.empty()) t.fail("points", std::string(problem));
    for (const FuzzyTerm& other : terms) {
      if (other.name == term.name) t.fail("name", "term '" + term.name + "' is defined twice");
    }
    t.finish();
    terms.push_back(std::move(term));
  }
  n.finish();
  LinguisticVariable v(name, lo, hi, std::move(terms));
  if (const auto x = v.uncoveredPoint()) {
    n.fail("terms", "the terms leave part of the range uncovered: every term has degree 0 at " + numberText(*x));
  }
  return v;
}

SingletonOutput readOutput(const ConfigNode& n) {
  SingletonOutput o;
  n.require("name");
  o.name = n.text("name", "");
  o.defaultValue = n.number("default", 0.0, -kHuge, kHuge);
  const ConfigNode terms = n.map("terms");
  for (const auto& [name, value] : terms.entries()) o.terms.push_back({name, value.asNumber(-kHuge, kHuge)});
  if (o.terms.empty()) n.fail("terms", "expected a mapping of output term names to values");
  n.finish();
  return o;
}

/// The cells of table level `depth` into cells[offset ...] (row-major), with located errors.
void readCells(const ConfigNode& n, const std::vector<LinguisticVariable>& inputs, const SingletonOutput& output,
               std::size_t depth, std::size_t offset, std::vector<int>& cells) {
  const LinguisticVariable& v = inputs[depth];
  std::size_t stride = 1;
  for (std::size_t i = depth + 1; i < inputs.size(); ++i) stride *= static_cast<std::size_t>(inputs[i].size());
  if (depth + 1 == inputs.size()) {
    if (!n.isSequence()) n.failHere("expected a list of " + std::to_string(v.size()) + " output terms, one per term of " + v.name());
    const std::vector<ConfigNode> items = n.items();
    if (items.size() != static_cast<std::size_t>(v.size())) {
      n.failHere("expected " + std::to_string(v.size()) + " cells, one per term of " + v.name() + ", got " +
                 std::to_string(items.size()));
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string term = items[i].asText();
      if (term == "-") continue;
      const auto index = output.termIndex(term);
      if (!index) items[i].failHere("'" + term + "' is not a term of the output " + output.name);
      cells[offset + i] = *index;
    }
    return;
  }
  if (!n.isMap()) n.failHere("expected a mapping from the terms of " + v.name() + " to table rows");
  std::vector<bool> seen(static_cast<std::size_t>(v.size()), false);
  for (const auto& [key, row] : n.entries()) {
    const auto index = v.termIndex(key);
    if (!index) row.failHere("'" + key + "' is not a term of " + v.name());
    seen[static_cast<std::size_t>(*index)] = true;
    readCells(row, inputs, output, depth + 1, offset + static_cast<std::size_t>(*index) * stride, cells);
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) n.failHere("the table has no row for term '" + v.terms()[i].name + "' of " + v.name());
  }
}

/// "if A is X and B is Y then OUT is Z [with W]".
FuzzyRule parseRule(const ConfigNode& item, const std::vector<LinguisticVariable>& inputs, const SingletonOutput& output) {
  const std::string text = item.asText();
  const auto fail = [&](const std::string& what) { item.failHere("rule '" + text + "': " + what); };
  if (text.rfind("if ", 0) != 0) fail("expected 'if <input> is <term> [and ...] then <output> is <term> [with <weight>]'");
  const std::size_t thenPos = text.find(" then ");
  if (thenPos == std::string::npos) fail("missing ' then '");
  FuzzyRule rule;
  std::string antecedent = text.substr(3, thenPos - 3);
  bool any = false;
  while (!antecedent.empty()) {
    const std::size_t andPos = antecedent.find(" and ");
    const std::string clause = antecedent.substr(0, andPos);
    antecedent = andPos == std::string::npos ? "" : antecedent.substr(andPos + 5);
    const std::size_t isPos = clause.find(" is ");
    if (isPos == std::string::npos) fail("expected '<input> is <term>' in '" + clause + "'");
    const std::string var = clause.substr(0, isPos), term = clause.substr(isPos + 4);
    std::size_t i = 0;
    while (i < inputs.size() && inputs[i].name() != var) ++i;
    if (i == inputs.size()) fail("'" + var + "' is not an input");
    const auto t = inputs[i].termIndex(term);
    if (!t) fail("'" + term + "' is not a term of " + var);
    if (rule.terms[i] != FuzzyRule::kAny) fail("'" + var + "' appears twice");
    rule.terms[i] = *t;
    any = true;
  }
  if (!any) fail("no antecedent");
  std::string consequent = text.substr(thenPos + 6);
  if (const std::size_t withPos = consequent.find(" with "); withPos != std::string::npos) {
    const std::string w = consequent.substr(withPos + 6);
    try {
      std::size_t used = 0;
      rule.weight = std::stod(w, &used);
      if (used != w.size()) throw std::invalid_argument(w);
    } catch (const std::exception&) {
      fail("the weight '" + w + "' is not a number");
    }
    if (!(rule.weight >= 0.0 && rule.weight <= 1.0)) fail("the weight must be in [0, 1]");
    consequent = consequent.substr(0, withPos);
  }
  const std::string prefix = output.name + " is ";
  if (consequent.rfind(prefix, 0) != 0) fail("expected 'then " + output.name + " is <term>'");
  const auto o = output.termIndex(consequent.substr(prefix.size()));
  if (!o) fail("'" + consequent.substr(prefix.size()) + "' is not a term of the output " + output.name);
  rule.output = *o;
  return rule;
}

}  // namespace

LinguisticVariable readLinguisticVariable(const ConfigNode& node) { return readVariableNode(node); }

FuzzySystem readFuzzySystem(const ConfigNode& node, const std::string& name) {
  const FuzzyAnd andMethod = node.choice("and", FuzzyAnd::Minimum, kFuzzyAndNames);
  std::vector<LinguisticVariable> inputs;
  for (const ConfigNode& v : node.sequence("inputs")) inputs.push_back(readVariableNode(v));
  if (inputs.empty() || inputs.size() > FuzzySystem::kMaxInputs) node.fail("inputs", "expected a list of 1 to 3 input variables");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (inputs[i].name() == inputs[j].name()) node.fail("inputs", "input '" + inputs[i].name() + "' is defined twice");
    }
  }
  const SingletonOutput output = readOutput(node.map("output"));

  std::vector<FuzzyRule> rules;
  if (node.has("table")) {
    std::size_t count = 1;
    for (const auto& v : inputs) count *= static_cast<std::size_t>(v.size());
    std::vector<int> cells(count, FuzzyRule::kAny);
    readCells(node.child("table"), inputs, output, 0, 0, cells);
    rules = rulesFromTable(inputs, cells);
  }
  for (const ConfigNode& item : node.sequence("rules")) rules.push_back(parseRule(item, inputs, output));
  if (rules.empty()) node.failHere("a fuzzy system needs a table or rules");
  node.finish();
  try {
    return FuzzySystem(name, std::move(inputs), output, std::move(rules), andMethod);
  } catch (const std::invalid_argument& e) {
    node.failHere(e.what());
  }
}

ObservationSource observationSourceAt(const ConfigNode& node, std::string_view key, const std::string& name, std::string_view role) {
  try {
    return requireObservationSource(name, role);
  } catch (const std::invalid_argument& e) {
    node.fail(key, e.what());
  }
}

}  // namespace gnplab
