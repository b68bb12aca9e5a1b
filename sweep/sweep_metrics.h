// The metrics a sweep records per run (results.csv columns, rank_by choices): one table of
// name, unit-bearing meaning and whether lower is better, read from a run's RunResult.
#pragma once

#include <string>
#include <vector>

#include "sim/experiment.h"

namespace vmsim {

struct SweepMetric {
  const char* name;  // column name, unit suffixed: "rms_position_error_m"
  const char* description;
  bool lower_is_better;  // ranking direction
};

// The metrics in results.csv column order.
const std::vector<SweepMetric>& sweepMetrics();
// Index into sweepMetrics(), or -1.
int findSweepMetric(const std::string& name);
// "rms_position_error_m, max_position_error_m, ..." for error messages.
std::string sweepMetricNames();

// The values of sweepMetrics() for one run, in the same order.
std::vector<double> sweepMetricValues(const RunResult& r);

}  // namespace vmsim
