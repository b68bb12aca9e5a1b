#include "sim/log/run_log.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/config/config_schema.h"
#include "core/control/rate_controller.h"
#include "core/io/atomic_file.h"
#include "core/io/csv_row_writer.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/solvers/jacobian_measures.h"
#include "core/solvers/singular_values.h"
#include "core/tasks/sensed_distance_task.h"
#include "sim/model/kinematic_chain.h"
#include "sim/plant.h"

namespace vmsim {

namespace {

void addQuaternion(LogColumns* c, const std::string& prefix, const std::string& what) {
  for (const char* a : {"qw", "qx", "qy", "qz"}) {
    c->add(prefix + a, "", what + " orientation, unit quaternion (w, x, y, z), world frame");
  }
}

double* putQuaternion(const Eigen::Matrix3d& R, double* out) {
  const Eigen::Quaterniond q(R);
  *out++ = q.w();
  *out++ = q.x();
  *out++ = q.y();
  *out++ = q.z();
  return out;
}

// The measures block's payload: the ee task Jacobian, m x n column-major, copied by the tick;
// the writer thread computes its measures (core/solvers/jacobian_measures.h).
void addMeasuresOnTheWriterThread(LogColumns* block, int m, int n) {
  block->payload = static_cast<size_t>(m) * static_cast<size_t>(n);
  block->capture = [](const TickRecord& tick, double* payload) {
    const Eigen::MatrixXd& J = tick.controller->eeJacobian();
    std::copy(J.data(), J.data() + J.size(), payload);
  };
  struct Buffers {  // the writer thread's, sized here: derive() does not allocate
    Eigen::MatrixXd J;
    JacobianMeasurer measurer;
    SingularValues certificate;
  };
  auto b = std::make_shared<Buffers>();
  b->J = Eigen::MatrixXd::Zero(m, n);
  b->measurer.of(b->J);
  b->certificate.certainlyAtLeast(b->J, 1.0);
  block->derive = [b](const double* payload, bool written, double min_sigma_min, double* out) {
    b->J = Eigen::Map<const Eigen::MatrixXd>(payload, b->J.rows(), b->J.cols());
    // A row not written counts only if its sigma_min is below the run's smallest so far; one
    // Cholesky factorisation shows most rows' is not (the measures would cost ~1 us a row).
    // Where it shows that, the measures compute() gives are >= min_sigma_min too.
    if (!written && b->certificate.certainlyAtLeast(b->J, min_sigma_min)) {
      out[0] = min_sigma_min;
      out[1] = out[2] = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    const JacobianMeasures jm = b->measurer.of(b->J);
    out[0] = jm.sigma_min;
    out[1] = jm.manipulability;
    out[2] = jm.condition;
  };
}

}  // namespace

namespace {

// t, the target and the end effector (position, orientation), the ee errors.
LogColumns taskBlock() {
  LogColumns task;
  task.add(log_column::kTime, "s", "time of the control tick");
  for (const char* a : {"x", "y", "z"}) task.add(std::string("target_") + a, "m", "target position, world frame");
  addQuaternion(&task, "target_", "target");
  for (const char* a : {"x", "y", "z"}) task.add(std::string("ee_") + a, "m", "end-effector position, world frame");
  addQuaternion(&task, "ee_", "end-effector");
  task.add(log_column::kPositionError, "m", "|p_d - p|");
  task.add(log_column::kOrientationError, "rad", "|rotvec(R_d R^T)| (computed for every task)");
  task.fill = [](const TickRecord& k, double* out) {
    *out++ = k.t;
    for (int a = 0; a < 3; ++a) *out++ = k.target.p[a];
    out = putQuaternion(k.target.R, out);
    for (int a = 0; a < 3; ++a) *out++ = k.ee.p[a];
    out = putQuaternion(k.ee.R, out);
    *out++ = k.pos_err;
    *out = k.ori_err;
  };
  return task;
}

// Whether each arm joint is a slide (else a hinge), for the units.
std::vector<bool> armSlides(const Plant& plant) {
  std::vector<bool> slide;
  for (int j : plant.armJointIds()) slide.push_back(plant.model()->jnt_type[j] == mjJNT_SLIDE);
  return slide;
}

// Arm joints: positions, measured velocities, dynamic mode: the generalized force applied.
LogColumns armBlock(const Plant& plant) {
  const std::vector<bool> slide = armSlides(plant);
  const auto unit = [&](size_t j, const char* linear, const char* angular) { return slide[j] ? linear : angular; };
  const std::vector<std::string>& joints = plant.armJointNames();
  const bool dynamic = plant.mode() == SimMode::Dynamic;
  LogColumns arm;
  for (size_t j = 0; j < joints.size(); ++j) arm.add("q_" + joints[j], unit(j, "m", "rad"), "arm joint position");
  for (size_t j = 0; j < joints.size(); ++j) {
    arm.add("qdot_" + joints[j], unit(j, "m/s", "rad/s"), "arm joint velocity, measured (qvel)");
  }
  if (dynamic) {
    for (size_t j = 0; j < joints.size(); ++j) {
      arm.add("tau_" + joints[j], unit(j, "N", "N m"),
              "joint torque (force) applied by the last physics step: torque loop (qfrc_applied) + "
              "the model's actuators (qfrc_actuator)");
    }
  }
  arm.fill = [qadr = plant.armQposAddresses(), vadr = plant.armDofAddresses(), dynamic](const TickRecord& k,
                                                                                        double* out) {
    for (int a : qadr) *out++ = k.data->qpos[a];
    for (int a : vadr) *out++ = k.data->qvel[a];
    if (dynamic) {
      for (int a : vadr) *out++ = k.data->qfrc_applied[a] + k.data->qfrc_actuator[a];
    }
  };
  return arm;
}

// Joints off the controlled chain (fingers, a second arm): their positions, so that the log
// holds the whole configuration (vmsim replay, export).
LogColumns uncontrolledBlock(const Plant& plant) {
  const mjModel* m = plant.model();
  LogColumns other;
  std::vector<int> adr;
  for (int j : plant.uncontrolledJoints()) {
    other.add(log_column::kUncontrolledPrefix + jointName(m, j), m->jnt_type[j] == mjJNT_SLIDE ? "m" : "rad",
              "position of a joint the controller does not command (off the chain to the end effector)");
    adr.push_back(m->jnt_qposadr[j]);
  }
  other.fill = [adr](const TickRecord& k, double* out) {
    for (int a : adr) *out++ = k.data->qpos[a];
  };
  return other;
}

// zeta: the vehicle's DOFs (by their log names) first, then the arm joints.
LogColumns zetaBlock(const Plant& plant) {
  const std::vector<bool> slide = armSlides(plant);
  LogColumns zeta;
  const size_t nnu = static_cast<size_t>(plant.nnu());
  for (size_t k = 0; k < nnu; ++k) {
    zeta.add(log_column::kZetaPrefix + plant.vehicle()->nuLogNames()[k], plant.vehicle()->nuUnits()[k],
             "commanded vehicle quasi-velocity (after limits)");
  }
  const std::vector<std::string>& joints = plant.armJointNames();
  for (size_t j = 0; j < joints.size(); ++j) {
    zeta.add(log_column::kZetaPrefix + joints[j], slide[j] ? "m/s" : "rad/s",
             "commanded joint velocity (after limits)");
  }
  zeta.fill = [](const TickRecord& k, double* out) {
    for (Eigen::Index a = 0; a < k.zeta->size(); ++a) out[a] = (*k.zeta)[a];
  };
  return zeta;
}

LogColumns measuresBlock(const Plant& plant, const RateController* controller) {
  LogColumns measures;
  measures.add(log_column::kSigmaMin, "", "smallest singular value of the task Jacobian (m, or m and rad rows)");
  measures.add(log_column::kManipulability, "", "sqrt(det(J J^T)) of the task Jacobian");
  measures.add("condition", "", "sigma_max / sigma_min of the task Jacobian");
  measures.add("limit_scale", "", "factor the velocity limits scaled zeta by (1 = not limited)");
  if (controller) {
    // The three measures on the writer thread, from the ee task Jacobian of this tick.
    addMeasuresOnTheWriterThread(&measures, controller->taskDim(), plant.nzeta());
    measures.fill = [](const TickRecord& k, double* out) { out[3] = k.limit_scale; };
  } else {  // no controller (a log read back): no measures
    measures.fill = [](const TickRecord& k, double* out) {
      out[0] = out[1] = out[2] = 0;
      out[3] = k.limit_scale;
    };
  }
  return measures;
}

// The task stack: read from the tasks after the tick (they hold its errors and active sets).
LogColumns stackBlock(const RateController& controller) {
  LogColumns tasks;
  std::vector<const Task*> set_based;
  for (const Task* t : controller.tasks()) {
    tasks.add("err_" + t->name(), "", "error norm of the task (its own units: m, rad or mixed)");
  }
  for (const Task* t : controller.tasks()) {
    if (!t->setBased()) continue;
    tasks.add("activation_" + t->name(), "", "activation of the set-based task: its largest row's, 0..1");
    set_based.push_back(t);
  }
  std::vector<const SensedDistanceTask*> sensed;
  for (const Task* t : controller.tasks()) {
    const auto* s = dynamic_cast<const SensedDistanceTask*>(t);
    if (!s) continue;
    const bool altitude = t->name().rfind("vehicle_altitude", 0) == 0;
    tasks.add(altitude ? "altitude" + t->name().substr(16) : "clearance_" + t->name(), "m",
              altitude ? "height of the vehicle origin over the nearest geom below it (inf: nothing below)"
                       : "smallest distance between the robot's bodies and the task's obstacle geoms (inf: beyond "
                         "the margin)");
    sensed.push_back(s);
  }
  tasks.fill = [all = controller.tasks(), set_based, sensed](const TickRecord&, double* out) {
    for (const Task* t : all) *out++ = t->errorNorm();
    for (const Task* t : set_based) *out++ = t->activationLevel();
    for (const SensedDistanceTask* s : sensed) *out++ = s->smallestValue();
  };
  return tasks;
}

LogColumns clearanceGuardBlock() {
  LogColumns guard;
  guard.add("clearance_guard", "", "1: the altitude / clearance guarantee scaled the command at this tick");
  guard.fill = [](const TickRecord& k, double* out) { out[0] = k.clearance_guard_acted ? 1 : 0; };
  return guard;
}

LogColumns rangeGuardBlock() {
  LogColumns guard;
  guard.add("joint_margin", "rad | m", "closest approach of a controlled joint to a range end (< 0: outside)");
  guard.add("range_guard", "", "1: the joint-range guarantee reduced the command at this tick");
  guard.fill = [](const TickRecord& k, double* out) {
    out[0] = k.joint_margin;
    out[1] = k.range_guard_acted ? 1 : 0;
  };
  return guard;
}

}  // namespace

namespace {

// environment.current: the water velocity the fluid model sees (mjOption.wind), world frame.
LogColumns currentBlock(const Plant& plant) {
  LogColumns c;
  for (const char* a : {"x", "y", "z"}) c.add(std::string("current_") + a, "m/s", "water current, world frame");
  c.fill = [&plant](const TickRecord&, double* out) {
    const Eigen::Vector3d v = plant.current();
    for (int k = 0; k < 3; ++k) out[k] = v[k];
  };
  return c;
}

}  // namespace

std::vector<LogColumns> runLogColumns(const Plant& plant, const RateController* controller) {
  std::vector<LogColumns> blocks;
  blocks.push_back(taskBlock());
  if (const Vehicle* vehicle = plant.vehicle()) blocks.push_back(vehicle->logColumns());
  if (plant.currentGiven()) blocks.push_back(currentBlock(plant));
  blocks.push_back(armBlock(plant));
  if (!plant.uncontrolledJoints().empty()) blocks.push_back(uncontrolledBlock(plant));
  blocks.push_back(zetaBlock(plant));
  blocks.push_back(measuresBlock(plant, controller));
  if (!controller) return blocks;
  if (controller->tasks().size() > 1) blocks.push_back(stackBlock(*controller));
  if (controller->guaranteeOn()) blocks.push_back(rangeGuardBlock());
  bool sensed = false;
  for (const Task* t : controller->tasks()) sensed = sensed || dynamic_cast<const SensedDistanceTask*>(t) != nullptr;
  if (sensed) blocks.push_back(clearanceGuardBlock());
  return blocks;
}

int logColumnCount(const Plant& plant, const RateController* controller) {
  size_t n = 0;
  for (const LogColumns& b : runLogColumns(plant, controller)) n += b.names.size();
  return static_cast<int>(n);
}

std::vector<LogColumnInfo> logColumnTable(const std::vector<LogColumns>& blocks) {
  std::vector<LogColumnInfo> table;
  for (const LogColumns& b : blocks) {
    for (size_t i = 0; i < b.names.size(); ++i) table.push_back({b.names[i], b.unit(i), b.meaning(i)});
  }
  return table;
}

RunLogWriter::RunLogWriter(std::string path, int log_every, const RateController* controller)
    : path_(std::move(path)), log_every_(log_every), controller_(controller) {}

RunLogWriter::~RunLogWriter() {
  if (rows_) rows_->finish();  // the writer thread is done with the stream before the file goes
}

void RunLogWriter::onStart(const Plant& plant, const Config&) {
  blocks_ = runLogColumns(plant, controller_);
  std::string header;
  size_t columns = 0;
  for (const LogColumns& b : blocks_) {
    for (const std::string& n : b.names) {
      if (n == log_column::kSigmaMin && b.derive) sigma_column_ = static_cast<long>(columns);
      header += (columns++ ? "," : "") + n;
    }
  }
  size_t payload = 0;
  for (const LogColumns& b : blocks_) payload += b.payload;
  if (!path_.empty()) {
    file_ = std::make_unique<AtomicFile>(path_);
    file_->stream() << header << '\n';
  }
  columns_ = columns;
  row_.assign(columns + payload, 0.0);
  RowDeriver* deriver = payload ? this : nullptr;  // a private base: converted here
  if (file_ || deriver)
    rows_ = std::make_unique<CsvRowWriter>(file_ ? &file_->stream() : nullptr, columns, payload, deriver);
}

void RunLogWriter::onTick(const Plant&, const TickRecord& tick) {
  const bool logged = logs(tick.index);
  if (!rows_ || (!logged && sigma_column_ < 0)) return;
  double* out = row_.data();
  double* payload = row_.data() + columns_;
  for (const LogColumns& b : blocks_) {
    if (logged) b.fill(tick, out);
    out += b.names.size();
    if (b.payload) {
      b.capture(tick, payload);
      payload += b.payload;
    }
  }
  rows_->push(row_.data(), logged);  // derived, then formatted and written on the writer thread
}

void RunLogWriter::derive(double* row, bool written) {  // the writer thread
  double* out = row;
  const double* payload = row + columns_;
  for (const LogColumns& b : blocks_) {
    if (b.payload) {
      b.derive(payload, written, min_sigma_min_, out);
      payload += b.payload;
    }
    out += b.names.size();
  }
  if (sigma_column_ >= 0) min_sigma_min_ = std::min(min_sigma_min_, row[sigma_column_]);
}

double RunLogWriter::drainMinSigmaMin() {
  if (rows_) rows_->finish();  // joins the writer: its rows and min_sigma_min_ are done
  return min_sigma_min_;
}

void RunLogWriter::onFinish(const Plant&, const RunResult&) {
  if (file_) {
    rows_->finish();  // every row in the stream before the commit checks and renames it
    file_->commit();
    file_.reset();
  }
}

// --- reader ---

namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace
bool CsvLog::has(const std::string& name) const {
  for (const auto& n : names) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& CsvLog::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return columns[i];
  }
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < 40; ++i) list += (i ? ", " : "") + clipForMessage(names[i]);
  if (names.size() > 40) list += ", ... (" + std::to_string(names.size()) + " columns)";
  throw std::runtime_error(path + ":1: no column '" + clipForMessage(name) + "'; columns are: " + list);
}

std::vector<std::string> CsvLog::namesWithPrefix(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (n.rfind(prefix, 0) == 0) out.push_back(n);
  }
  return out;
}

std::string runFile(const std::string& run_dir, const std::string& name) {
  return (std::filesystem::path(run_dir) / name).string();
}

CsvLog readCsvLog(const std::string& path) {
  // A log of a run an hour long at every tick is well under 4 GiB; a device or FIFO would hang.
  const std::string problem = inputFileProblem(path, 4ull << 30);
  if (!problem.empty() && problem != "does not exist")
    throw std::runtime_error(path + ": cannot read the log: it " + problem);
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open the log: " + std::strerror(errno));
  }
  CsvLog log;
  log.path = path;
  std::string line;
  if (!std::getline(in, line) || trim(line).empty()) {
    throw std::runtime_error(path + ":1: the log is empty (expected a header line of column names)");
  }
  log.names = splitCommas(trim(line));
  log.columns.assign(log.names.size(), {});
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = splitCommas(trim(line));
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    if (fields.size() != log.names.size()) {
      throw std::runtime_error(at + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(log.names.size()) + " (a row cut short, or a log of another run)");
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double value = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || end == nullptr || *end != '\0') {
        throw std::runtime_error(at + "column '" + clipForMessage(log.names[i]) + "': '" + clipForMessage(fields[i]) +
                                 "' is not a number");
      }
      log.columns[i].push_back(value);
    }
    log.row_lines.push_back(line_no);
  }
  return log;
}

}  // namespace vmsim
