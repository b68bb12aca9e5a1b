// The distances of a stack's vehicle_altitude and obstacle tasks, measured on the MuJoCo state
// at every control tick (core/tasks/sensed_distance_task.h reads them), in the stack's order:
//   altitude   the vehicle origin's height over the nearest geom straight below it: a ray down
//              the world -z axis (mj_ray), cast again past every geom of the robot itself;
//              +inf where nothing is below. d_dot = e_z^T (the origin's velocity over zeta):
//              the ground is taken as level under the vehicle (a slope's own rate is left out).
//   clearance  per robot body (the task's `bodies`, default every body of the arm and the
//              vehicle): the smallest distance between its geoms and the named obstacle geoms,
//              from MuJoCo's narrow-phase collision functions (mjCOLLISIONFUNC) with the
//              task's bound + margin as the search margin (exact for spheres, capsules, boxes
//              and planes; the convex approximation of MuJoCo otherwise); +inf beyond it.
//              d_dot = -n^T v(p), n the unit normal from the body's closest point p towards the
//              obstacle's, v(p) = Jp zeta the point's velocity (obstacles are static).
// Sized at construction; measure() does not allocate.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/config/config.h"
#include "core/tasks/task.h"
#include "sim/plant.h"

namespace vmsim {

class DistanceSensors {
 public:
  // One sensor per vehicle_altitude / obstacle task of config.tasks, in order. Throws
  // ConfigError naming the task's line where a geom or body is not in the model.
  DistanceSensors(const Config& config, const Plant& plant);
  bool empty() const { return sensors_.empty(); }
  // The rows of the sensor of tasks[i] (the i-th task of the config), -1 for other tasks.
  int sensorOf(size_t task) const;
  int rows(int sensor) const { return static_cast<int>(readings_[static_cast<size_t>(sensor)].d.size()); }
  // Measures every sensor on `d` (the plant's data or a scratch copy, kinematics up to date);
  // with jacobians false the distances only (their Jacobian rows keep their last values).
  void measure(Plant* plant, const mjData* d, bool jacobians = true);
  const std::vector<SensedDistances>& readings() const { return readings_; }
  // For logs: sensor i's name (vehicle_altitude, obstacle, obstacle_2, ...), whether it is an
  // altitude, its bound [m], and its smallest reading now.
  const std::string& name(int sensor) const { return sensors_[static_cast<size_t>(sensor)].name; }
  bool isAltitude(int sensor) const { return sensors_[static_cast<size_t>(sensor)].altitude; }
  double bound(int sensor) const { return sensors_[static_cast<size_t>(sensor)].bound; }
  double smallest(int sensor) const;
  // Readings beyond this are +inf (bound + margin) [m].
  double range(int sensor) const { return sensors_[static_cast<size_t>(sensor)].range; }
  // Whether every sensor is an obstacle clearance between spheres and capsules only: readings
  // that are exact distances between the sets (which move by at most what their points move).
  bool exactClearancesOnly(const mjModel* m) const;
  // A lower bound [m] of the altitude reading at any state where the vehicle origin lies
  // within `moved` [m] of where it is on `d` (the rest of the scene where it is on `d`): the
  // smallest distance from the origin to a geom outside the robot, less `moved`. A plane
  // counts its distance from the origin, any other geom its bounding sphere (geom_rbound), so
  // no ray from the origin meets a geom sooner. +inf with no geom outside the robot.
  double altitudeLowerBound(const mjModel* m, const mjData* d, double moved) const;

 private:
  struct Sensor {
    std::string name;
    bool altitude = false;
    double bound = 0, range = 0;               // [m]: the bound; readings beyond bound + margin are +inf
    std::vector<int> bodies;                   // obstacle: the robot bodies, one row each
    std::vector<std::vector<int>> body_geoms;  // their geoms
    std::vector<int> obstacles;                // obstacle geoms
  };
  void measureAltitude(Plant* plant, const mjData* d, bool jacobians, SensedDistances* out);
  void measureClearance(Plant* plant, const mjData* d, const Sensor& s, bool jacobians, SensedDistances* out);

  std::vector<Sensor> sensors_;
  std::vector<SensedDistances> readings_;
  std::vector<int> task_sensor_;  // per task of the config
  std::vector<char> robot_body_;  // per body: the robot's (vehicle and arm)
  int vehicle_body_ = -1;
  Eigen::Matrix3Xd Jp_;  // 3 x nzeta
};

}  // namespace vmsim
