#pragma once
/// What the workers of an MPI job serve (distributed/farm.hpp): the evaluations of an evolution
/// (an evaluator twin of rank 0's, built from the scenario) and the runs of a sweep.
#include "distributed/farm.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

inline constexpr const char* kEvaluationService = "gnp-evaluation";
inline constexpr const char* kSweepRunsService = "sweep-runs";

/// A scenario as rank 0 sends it: its path, resolved YAML and evolution threads. The worker
/// re-reads it (parseScenario), so the scenario rank 0 runs must be what its resolved YAML
/// says: change a loaded scenario with withOverrides only (tools/scenario/scenario.hpp).
void putScenario(distributed::ByteWriter& w, const Scenario& scenario);
Scenario getScenario(distributed::ByteReader& r);

/// What a worker needs to build the evaluator of `scenario`'s evolution.
distributed::Bytes evaluationSetup(const Scenario& scenario);
distributed::ServiceMaker evaluationService();
/// Defined in sweep.cpp.
distributed::ServiceMaker sweepRunsService();

/// Every service a gnplab worker rank serves.
distributed::ServiceTable experimentServices();

}  // namespace gnplab
