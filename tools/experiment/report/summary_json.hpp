#pragma once
/// The JSON pieces every summary.json shares (inside the library only: nlohmann's JSON stays out
/// of the installed headers).
#include <nlohmann/json.hpp>

#include "tools/experiment/run.hpp"

namespace gnplab {

/// The fields every summary.json opens with: format and gnplab versions, scenario and its
/// file, backend, controller.
nlohmann::ordered_json summaryJsonHead(const Scenario& scenario);
/// Every metric by its kSpanMetrics name: null when it has no value, counts as integers.
nlohmann::ordered_json metricsJson(const MetricValues& values);
/// summary.json's `episodes`: per environment its name, test, steps, terminated, metrics,
/// late_metrics and (training, with windows) its windows.
nlohmann::ordered_json episodesJson(const Scenario& scenario, const RunResult& result);

}  // namespace gnplab
