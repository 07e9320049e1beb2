#include "tools/scenario/gnp_config.hpp"

#include <filesystem>
#include <limits>

#include "sim/number_text.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/fuzzy_config.hpp"
#include "tools/scenario/gnp_individual_file.hpp"

namespace gnplab {

namespace {

using gnp::ActionKind;
using gnp::JudgmentFunction;
using gnp::ProcessingFunction;

constexpr int kMaxNodesPerFunction = 1000;

JudgmentFunction readJudgment(const ConfigNode& n) {
  JudgmentFunction j;
  n.require("name");
  j.name = n.text("name", "");
  if (n.has("near_wall_cm")) {
    // thesis chapter 5's wall judgment: which wall the robot is close to, from its coordinates.
    for (const char* key : {"input", "thresholds", "fuzzy"}) {
      if (n.has(key)) n.fail(key, "a wall judgment (near_wall_cm) takes no other input or regions");
    }
    j.nearWallCm = n.number("near_wall_cm", 20.0, 0.0, 1e6);
    j.branchNames = {"none"};
    for (Wall w : kWalls) j.branchNames.push_back("Wall " + std::to_string(wallNumber(w)));
    return j;
  }
  n.require("input");
  j.input = observationSourceAt(n, "input", n.text("input", ""), "the judgment input");
  const bool crisp = n.has("thresholds"), fuzzy = n.has("fuzzy");
  if (crisp == fuzzy) n.failHere("give either thresholds (crisp regions), fuzzy (a linguistic variable's terms) or near_wall_cm");
  if (crisp) {
    for (const ConfigNode& t : n.sequence("thresholds")) j.thresholds.push_back(t.asNumber(-1e6, 1e6));
    if (j.thresholds.empty()) n.fail("thresholds", "expected at least one threshold");
    for (std::size_t i = 1; i < j.thresholds.size(); ++i) {
      if (!(j.thresholds[i] > j.thresholds[i - 1])) n.fail("thresholds", "expected ascending thresholds");
    }
    j.branchNames.push_back("< " + numberText(j.thresholds.front()));
    for (std::size_t i = 1; i < j.thresholds.size(); ++i) {
      j.branchNames.push_back(numberText(j.thresholds[i - 1]) + " to " + numberText(j.thresholds[i]));
    }
    j.branchNames.push_back(">= " + numberText(j.thresholds.back()));
  } else {
    const ConfigNode f = n.map("fuzzy");
    if (!f.has("name")) f.set("name", std::string(observationSourceName(j.input)));
    j.fuzzy = readLinguisticVariable(f);
    for (const FuzzyTerm& t : j.fuzzy->terms()) j.branchNames.push_back(t.name);
  }
  return j;
}

ProcessingFunction readProcessing(const ConfigNode& n, const ControllerContext& ctx) {
  ProcessingFunction p;
  n.require("name");
  p.name = n.text("name", "");
  int kinds = 0;
  if (n.has("turn_deg")) {
    p.kind = ActionKind::Turn;
    p.turnDeg = n.number("turn_deg", 0.0, -180.0, 180.0);
    ++kinds;
  }
  if (n.has("speed")) {
    p.kind = ActionKind::SetSpeed;
    p.speed = n.number("speed", 0.0, -ctx.field.maxWheelSpeed, ctx.field.maxWheelSpeed);
    ++kinds;
  }
  if (n.has("speed_table")) {
    if (!n.flag("speed_table", true)) n.fail("speed_table", "write speed_table: true (or leave it out)");
    p.kind = ActionKind::SpeedTable;
    ++kinds;
  }
  if (n.has("controller")) {
    const ControllerConfig inner = ctx.registry.read(n.map("controller"), ctx);
    p.kind = ActionKind::Controller;
    p.controllerType = inner.type;
    p.makeController = inner.make;
    p.steeringOnly = n.flag("steering_only", p.steeringOnly);
    ++kinds;
  }
  if (n.has("avoid_wall")) {
    p.kind = ActionKind::AvoidWall;
    p.wall = wallFromNumber(static_cast<int>(n.integer("avoid_wall", 1, 1, kWallCount)));
    p.maxTurnDeg = n.number("max_turn_deg", p.maxTurnDeg, 0.1, 180.0);
    ++kinds;
  }
  if (kinds != 1) n.failHere("give exactly one of turn_deg, speed, speed_table, controller or avoid_wall");
  if (p.kind != ActionKind::Controller && n.has("steering_only")) n.fail("steering_only", "only a controller node takes steering_only");
  if (p.kind != ActionKind::AvoidWall && n.has("max_turn_deg")) n.fail("max_turn_deg", "only an avoid_wall node takes max_turn_deg");
  p.executionSteps = static_cast<int>(n.integer("execution_steps", p.executionSteps, 1, 1000));
  return p;
}

gnp::TimeConfig readTime(const ConfigNode& n) {
  gnp::TimeConfig t;
  t.model = n.choice("model", t.model, gnp::kTimeModelNames);
  t.judgmentCost = static_cast<int>(n.integer("judgment_cost", t.judgmentCost, 0, 1000));
  t.processingCost = static_cast<int>(n.integer("processing_cost", t.processingCost, 1, 1000));
  t.budget = static_cast<int>(n.integer("budget", t.budget, 1, 100000));
  t.maxJudgments = static_cast<int>(n.integer("max_judgments", t.maxJudgments, 1, 100000));
  t.judgmentCycle = n.choice("judgment_cycle", t.judgmentCycle, gnp::kJudgmentCycleNames);
  if (t.model == gnp::TimeModel::Budget && t.judgmentCost == 0) n.fail("judgment_cost", "the budget model needs a cost of at least 1");
  if (t.budget < std::max(t.judgmentCost, t.processingCost)) n.fail("budget", "the budget must cover the cost of any one node");
  n.finish();
  return t;
}

}  // namespace

ControllerConfig readGnpController(const ConfigNode& n, const ControllerContext& ctx) {
  const int subNodes = static_cast<int>(n.integer("sub_nodes", 1, 1, 16));
  const gnp::TimeConfig time = readTime(n.map("time"));
  gnp::GnpLearningConfig learning;
  const ConfigNode l = n.map("learning");
  learning.alpha = l.number("alpha", learning.alpha, 0.0, 1.0);
  learning.gamma = l.number("gamma", learning.gamma, 0.0, 1.0);
  learning.epsilon = l.number("epsilon", learning.epsilon, 0.0, 1.0);
  learning.learn = l.flag("learn", learning.learn);
  l.finish();

  std::vector<JudgmentFunction> judgments;
  std::vector<int> judgmentCounts;
  for (const ConfigNode& j : n.sequence("judgments")) {
    if (!j.isMap()) j.failHere("expected a mapping {name, input and thresholds or fuzzy, or near_wall_cm; nodes}");
    judgments.push_back(readJudgment(j));
    judgmentCounts.push_back(static_cast<int>(j.integer("nodes", 1, 0, kMaxNodesPerFunction)));
    j.finish();
  }
  std::vector<ProcessingFunction> processing;
  std::vector<int> processingCounts;
  n.require("processing");
  for (const ConfigNode& p : n.sequence("processing")) {
    if (!p.isMap()) p.failHere("expected a mapping {name, turn_deg | speed | speed_table | controller | avoid_wall, nodes}");
    processing.push_back(readProcessing(p, ctx));
    processingCounts.push_back(static_cast<int>(p.integer("nodes", 1, 0, kMaxNodesPerFunction)));
    p.finish();
  }
  const auto unique = [&](const auto& list, std::string_view key) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t k = 0; k < i; ++k) {
        if (list[i].name == list[k].name) n.fail(key, "two functions are named '" + list[i].name + "'");
      }
    }
  };
  unique(judgments, "judgments");
  unique(processing, "processing");

  auto config = std::make_shared<gnp::GnpConfig>();
  try {
    config->library = std::make_shared<const gnp::NodeLibrary>(std::move(judgments), std::move(judgmentCounts), std::move(processing),
                                                                 std::move(processingCounts), subNodes, time);
  } catch (const std::invalid_argument& e) {
    n.failHere(e.what());
  }
  config->learning = learning;
  config->wheelSeparationCm = ctx.field.wheelSeparationCm;
  if (n.has("individual")) {
    const std::filesystem::path file = n.text("individual", "");
    const std::string path = (file.is_absolute() ? file : std::filesystem::path(ctx.sourcePath).parent_path() / file).string();
    try {
      InputFile read;
      config->individual = readGnpIndividual(path, *config->library, &read);
      ctx.inputs->push_back(std::move(read));
    } catch (const ConfigError& e) {
      n.fail("individual", std::string("cannot use the individual: ") + e.what());
    }
    n.set("individual", std::filesystem::absolute(path).lexically_normal().string());
  } else {
    Rng rng(static_cast<std::uint64_t>(n.integer("individual_seed", 1, 0, std::numeric_limits<long long>::max())));
    config->individual = gnp::randomIndividual(*config->library, rng);
  }
  std::shared_ptr<const gnp::GnpConfig> shared = config;
  return {"gnp", [shared] { return std::make_unique<gnp::GnpController>(*shared); }, shared};
}

}  // namespace gnplab
