// log.csv, the run log, in one module: its columns, the writer (a RunObserver, like the
// renderer) and the reader. Format: a header of column names, then one row per logged control
// tick (every output.log_every-th), numbers in the shortest form that round-trips
// (std::to_chars), so equal runs give byte-identical logs. Written to a temporary file and
// renamed into place when the run finishes (core/io/atomic_file.h). The rows are formatted on
// a writer thread (core/io/csv_row_writer.h): a logged tick only copies its doubles into a ring.
// Columns, in file order (units: m, rad, s; frames: world unless named; each column's unit and
// meaning are in summary.json's "columns" and the README):
//   t | target_x/y/z, target_qw/qx/qy/qz | ee_x/y/z, ee_qw/qx/qy/qz | pos_err | ori_err
//   | the vehicle's own (Vehicle::logColumns: vehicle_x/y/z, vehicle_qw/qx/qy/qz, vehicle_roll/
//     pitch/yaw, nu_<log name> measured (floating: nu_surge .. nu_yaw_rate, wheeled:
//     nu_v_forward, nu_omega); floating dynamic: wrench_surge .. wrench_yaw; wheeled:
//     vehicle_slip, wheel_angle_<joint>, dynamic: wheel_cmd_<joint>)
//   | q_<arm joint> | qdot_<arm joint> (measured) | dynamic: tau_<arm joint> (applied)
//   | uncontrolled_q_<joint> (hinge/slide joints off the chain, e.g. fingers; only if any)
//   | zeta_<dof> (commanded, after limits; the vehicle's by their log names)
//   | sigma_min | manipulability | condition | limit_scale
//   | with a stack of more than one task: err_<task> per task (its error norm, task units),
//     activation_<task> per set-based task (its largest row activation, 0..1) | altitude per
//     vehicle_altitude task, clearance_<task> per obstacle task [m]; clearance_guard (1: the
//     altitude / clearance guarantee scaled the command) | with the joint-range guarantee on:
//     joint_margin [rad | m], range_guard (1: it reduced the command) (docs/task_priority.md)
// The actuator columns (tau_, wrench_, wheel_cmd_) hold what the last physics step before t
// applied.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/io/csv_row_writer.h"
#include "sim/experiment.h"
#include "sim/log/log_columns.h"

namespace vmsim {

// Column names that readers select by (never by position).
namespace log_column {
inline constexpr const char* kTime = "t";
inline constexpr const char* kPositionError = "pos_err";
inline constexpr const char* kOrientationError = "ori_err";
inline constexpr const char* kSigmaMin = "sigma_min";
inline constexpr const char* kManipulability = "manipulability";
inline constexpr const char* kZetaPrefix = "zeta_";
inline constexpr const char* kUncontrolledPrefix = "uncontrolled_q_";
}  // namespace log_column

class RateController;

// The column blocks of a run on `plant` (and `controller`'s task columns), in file order (above).
std::vector<LogColumns> runLogColumns(const Plant& plant, const RateController* controller = nullptr);
// How many columns log.csv has for that run (the run-size preflight's estimate).
int logColumnCount(const Plant& plant, const RateController* controller = nullptr);

// The blocks' columns in file order.
std::vector<LogColumnInfo> logColumnTable(const std::vector<LogColumns>& blocks);

class AtomicFile;

// Writes log.csv during a run: onStart opens the temporary file and writes the header,
// onTick writes every log_every-th tick's row, onFinish renames the file into place. With a
// controller it also computes the singular-value measures of every tick's ee task Jacobian on
// the writer thread (the logged ticks' columns and the run's smallest sigma_min): the one
// place vmsim computes them. path "": no file, the measures only.
class RunLogWriter : public RunObserver, private RowDeriver {
 public:
  // controller: for the task and measure columns (outlives the writer's run); nullptr: none.
  RunLogWriter(std::string path, int log_every, const RateController* controller = nullptr);
  ~RunLogWriter() override;  // an uncommitted log (the run threw) is removed
  void onStart(const Plant& plant, const Config& config) override;
  void onTick(const Plant& plant, const TickRecord& tick) override;
  void onFinish(const Plant& plant, const RunResult& result) override;
  // Waits until every tick's row is derived and written, then returns the smallest sigma_min
  // of all ticks (+inf for none, or without a controller). The file is committed by onFinish().
  double drainMinSigmaMin();

 private:
  std::string path_;
  int log_every_;
  const RateController* controller_;
  std::unique_ptr<AtomicFile> file_;
  std::vector<LogColumns> blocks_;
  size_t columns_ = 0;
  std::vector<double> row_;                         // columns_ values, then the blocks' payloads
  void derive(double* row, bool written) override;  // the blocks' derive(), on the writer thread
  std::unique_ptr<CsvRowWriter> rows_;              // formats and writes the rows on its own thread
  long sigma_column_ = -1;                          // the derived sigma_min column, -1 where there is none
  double min_sigma_min_ = std::numeric_limits<double>::infinity();  // of every tick; the writer thread's until drained
  bool logs(long index) const { return file_ && index % log_every_ == 0; }  // tick `index` has a row
};

// A log read back: column-major, columns selected by name.
struct CsvLog {
  std::string path;
  std::vector<std::string> names;            // header, in file order
  std::vector<std::vector<double>> columns;  // columns[i] holds every row of names[i]
  std::vector<long> row_lines;               // the file line of each row (the header is line 1)

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  bool has(const std::string& name) const;
  // Throws std::runtime_error naming the file and listing the columns if absent.
  const std::vector<double>& column(const std::string& name) const;
  // Names starting with `prefix` (e.g. "zeta_"), in file order.
  std::vector<std::string> namesWithPrefix(const std::string& prefix) const;
};

// Throws std::runtime_error "PATH[:LINE]: ..." if missing, not a regular file of at most 4 GiB,
// empty or malformed.
CsvLog readCsvLog(const std::string& path);

// The path of the file `name` (log.csv, summary.json, ...) in the run directory `run_dir`;
// `name` itself when run_dir is empty.
std::string runFile(const std::string& run_dir, const std::string& name);

}  // namespace vmsim
