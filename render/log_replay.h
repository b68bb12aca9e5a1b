// A finished run, replayed from its directory without simulating again: the config it ran
// (DIR/config.effective.yaml), its log (DIR/log.csv) and the state of every logged tick put
// back into a Plant's mjData:
//   arm joints        q_<joint>                         [rad | m]
//   other joints      uncontrolled_q_<joint>            [rad | m] (off the chain: fingers)
//   vehicle           vehicle_x, _y, _z [m], vehicle_qw, _qx, _qy, _qz (the free joint)
//   wheels            wheel_angle_<joint> [rad]         (wheeled base)
//   target (mocap)    target_x, _y, _z [m], target_qw, _qx, _qy, _qz
// The frames of `vmsim replay` are those of `vmsim render` of the same config (the renderer
// reads only qpos and the mocap pose), when the log has every tick (output.log_every = 1).
#pragma once

#include <string>
#include <vector>

#include "core/config/config.h"
#include "sim/experiment.h"
#include "sim/log/run_log.h"
#include "sim/log/summary_file.h"
#include "sim/plant.h"

namespace vmsim::render {

class LoggedRun {
 public:
  // Reads DIR/config.effective.yaml, DIR/summary.json (when there is one) and DIR/log.csv and
  // builds the plant. Every input must be a regular file (of at most 64 MiB, the log 4 GiB),
  // the run within the run-size limits unless allow_large (core/config/run_size.h), and the
  // log the one a run of the config writes (sim/log/log_matches_config.h). Throws ConfigError
  // naming the file (and line) and what is expected.
  explicit LoggedRun(const std::string& run_dir, bool allow_large = false);

  const Config& config() const { return config_; }
  Plant& plant() { return *plant_; }
  std::size_t rows() const { return log_.rows(); }
  const CsvLog& log() const { return log_; }
  // Writes row r's state into plant().data() (qpos of the arm, vehicle and wheels, the
  // target's mocap pose); kinematics are not run.
  void applyRow(std::size_t r);
  // Row r as the tick record observers get (t, target, ee, errors).
  TickRecord tick(std::size_t r) const;
  // The run's status from DIR/summary.json ("ok" when it has none).
  RunResult result() const;

 private:
  const std::vector<double>& col(const std::string& name) const;
  std::string dir_;
  Config config_;
  SummaryFile summary_;
  std::unique_ptr<Plant> plant_;
  CsvLog log_;
  struct Target {
    int qposadr;
    const std::vector<double>* values;
  };
  std::vector<Target> qpos_columns_;  // one per qpos entry the log restores
};

}  // namespace vmsim::render
