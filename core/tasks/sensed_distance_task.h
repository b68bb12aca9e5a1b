// An inequality task on distances the simulator measures (core/tasks/inequality_task.h):
//   vehicle_altitude  one row: the vehicle's height over the nearest geom straight below it,
//                     bound `min`, J = d(height)/d(zeta) (sim/distance_sensors.h);
//   obstacle          one row per robot body: its clearance to the nearest of the named
//                     obstacle geoms, bound `min_distance`, J = n^T J_p at the closest point.
// The readings come in TaskInputs::sensed[sensor]; a row that reads +inf (nothing in range)
// never takes part.
#pragma once

#include <string>

#include "core/tasks/inequality_task.h"

namespace vmsim {

class SensedDistanceTask final : public InequalityTask {
 public:
  SensedDistanceTask(std::string name, int rows, int sensor, double bound, double margin, const TaskModel& model,
                     const Eigen::VectorXd& gain, ActivationMode mode);

 private:
  void measure(const TaskInputs& in) override;
  int sensor_;
};

}  // namespace vmsim
