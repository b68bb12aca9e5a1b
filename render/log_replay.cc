#include "render/log_replay.h"

#include <stdexcept>

#include <Eigen/Geometry>

#include "core/config/run_size.h"
#include "core/control/rate_controller.h"
#include "core/io/text_file.h"
#include "sim/controller_setup.h"
#include "sim/log/log_matches_config.h"
#include "sim/model/kinematic_chain.h"

namespace vmsim::render {
namespace {

Eigen::Matrix3d rotationOf(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

}  // namespace

LoggedRun::LoggedRun(const std::string& run_dir, bool allow_large) : dir_(run_dir) {
  const std::string cfg = runFile(run_dir, "config.effective.yaml");
  const std::string log = runFile(run_dir, "log.csv");
  const std::string summary = runFile(run_dir, "summary.json");
  if (inputFileProblem(cfg) == "does not exist") {
    throw ConfigError(cfg + ": does not exist: DIR must be the --out of `vmsim run` or `vmsim render`");
  }
  config_ = loadConfigFile(cfg);  // a regular file of at most 64 MiB, validated as any config
  plant_ = std::make_unique<Plant>(config_);
  const RateController controller = makeRateController(config_, *plant_);
  std::vector<std::string> columns;
  for (const LogColumnInfo& c : logColumnTable(runLogColumns(*plant_, &controller))) columns.push_back(c.name);
  checkRunSize(config_, static_cast<int>(columns.size()), allow_large);  // as `vmsim run` would refuse it
  summary_ = readSummaryFile(summary);
  const std::string problem = inputFileProblem(log, 4ull << 30);
  if (!problem.empty()) {
    throw ConfigError(log + ": cannot read the run's log: it " + problem +
                      (problem == "does not exist" ? "" : std::string("; vmsim reads only regular files")));
  }
  checkLogFileSize(log, config_, columns);  // before reading it
  try {
    log_ = readCsvLog(log);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  checkLogMatchesConfig(log_, columns, config_, summary_, summary);
  const mjModel* m = plant_->model();
  const std::vector<std::string>& arm = plant_->armJointNames();
  for (std::size_t j = 0; j < arm.size(); ++j) {
    qpos_columns_.push_back({plant_->armQposAddresses()[j], &col("q_" + arm[j])});
  }
  for (int j : plant_->uncontrolledJoints()) {
    qpos_columns_.push_back({m->jnt_qposadr[j], &col(log_column::kUncontrolledPrefix + jointName(m, j))});
  }
  if (const Vehicle* v = plant_->vehicle()) {
    const int a = v->freeQposAdr();
    const char* names[7] = {"vehicle_x",  "vehicle_y",  "vehicle_z", "vehicle_qw",
                            "vehicle_qx", "vehicle_qy", "vehicle_qz"};
    for (int k = 0; k < 7; ++k) qpos_columns_.push_back({a + k, &col(names[k])});
    for (int j : v->ownJoints()) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
      const char* n = mj_id2name(m, mjOBJ_JOINT, j);
      qpos_columns_.push_back({m->jnt_qposadr[j], &col(std::string("wheel_angle_") + (n ? n : ""))});
    }
  }
}

const std::vector<double>& LoggedRun::col(const std::string& name) const {
  try {
    return log_.column(name);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string(e.what()) + " (a log of an older vmsim cannot be replayed)");
  }
}

void LoggedRun::applyRow(std::size_t r) {
  mjData* d = plant_->data();
  for (const Target& t : qpos_columns_) d->qpos[t.qposadr] = (*t.values)[r];
  const int mocap = plant_->targetMocapId();
  if (mocap >= 0) {
    for (int a = 0; a < 3; ++a) d->mocap_pos[3 * mocap + a] = col(std::string("target_") + "xyz"[a])[r];
    const char* q[4] = {"target_qw", "target_qx", "target_qy", "target_qz"};
    for (int a = 0; a < 4; ++a) d->mocap_quat[4 * mocap + a] = col(q[a])[r];
  }
  d->time = col("t")[r];
}

TickRecord LoggedRun::tick(std::size_t r) const {
  TickRecord rec;
  rec.t = col("t")[r];
  rec.target.p = {col("target_x")[r], col("target_y")[r], col("target_z")[r]};
  rec.target.R = rotationOf(col("target_qw")[r], col("target_qx")[r], col("target_qy")[r], col("target_qz")[r]);
  rec.ee.p = {col("ee_x")[r], col("ee_y")[r], col("ee_z")[r]};
  rec.ee.R = rotationOf(col("ee_qw")[r], col("ee_qx")[r], col("ee_qy")[r], col("ee_qz")[r]);
  rec.pos_err = col("pos_err")[r];
  rec.ori_err = col("ori_err")[r];
  return rec;
}

RunResult LoggedRun::result() const {
  RunResult r;
  r.status = summary_.status;
  r.reason = summary_.reason;
  return r;
}

}  // namespace vmsim::render
