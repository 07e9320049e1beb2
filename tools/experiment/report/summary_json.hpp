#pragma once
/// The JSON pieces every summary.json shares (inside the library only: nlohmann's JSON stays out
/// of the installed headers).
#include <nlohmann/json.hpp>

#include "tools/experiment/run.hpp"

namespace gnplab {

/// file, backend, controller.
nlohmann::ordered_json summaryJsonHead(const Scenario& scenario);
/// Every metric by its kSpanMetrics name: null when it has no value, counts as integers.
nlohmann::ordered_json metricsJson(const MetricValues& values);
/// late_metrics and (training, with windows) its windows.
nlohmann::ordered_json episodesJson(const Scenario& scenario, const RunResult& result);

}  // namespace gnplab
