#include "sim/run_log.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/text_file.h"
#include "core/atomic_file.h"
#include "core/csv_row_writer.h"
#include "core/rate_controller.h"
#include "sim/plant.h"

namespace vmsim {

std::vector<LogColumns> runLogColumns(const Plant& plant, const RateController* controller) {
  std::vector<LogColumns> blocks;
  blocks.push_back({{log_column::kTime, "target_x", "target_y", "target_z", "ee_x", "ee_y", "ee_z",
                     log_column::kPositionError, log_column::kOrientationError},
                    [](const TickRecord& k, double* out) {
                      *out++ = k.t;
                      for (int a = 0; a < 3; ++a) *out++ = k.target.p[a];
                      for (int a = 0; a < 3; ++a) *out++ = k.ee.p[a];
                      *out++ = k.pos_err;
                      *out = k.ori_err;
                    }});
  if (const Vehicle* vehicle = plant.vehicle()) blocks.push_back(vehicle->logColumns());

  LogColumns q;
  for (const std::string& n : plant.armJointNames()) q.names.push_back("q_" + n);
  q.fill = [adr = plant.armQposAddresses()](const TickRecord& k, double* out) {
    for (int a : adr) *out++ = k.data->qpos[a];
  };
  blocks.push_back(std::move(q));

  LogColumns zeta;
  for (const std::string& n : plant.dofNames()) zeta.names.push_back(log_column::kZetaPrefix + n);
  zeta.fill = [](const TickRecord& k, double* out) {
    for (Eigen::Index a = 0; a < k.zeta->size(); ++a) out[a] = (*k.zeta)[a];
  };
  blocks.push_back(std::move(zeta));

  blocks.push_back({{log_column::kSigmaMin, log_column::kManipulability, "condition", "limit_scale"},
                    [](const TickRecord& k, double* out) {
                      out[0] = k.sigma_min;
                      out[1] = k.manipulability;
                      out[2] = k.condition;
                      out[3] = k.limit_scale;
                    }});
  if (!controller) return blocks;

  // The task stack: read from the tasks after the tick (they hold its errors and active sets).
  if (controller->tasks().size() > 1) {
    LogColumns tasks;
    std::vector<const Task*> set_based;
    for (const Task* t : controller->tasks()) tasks.names.push_back("err_" + t->name());
    for (const Task* t : controller->tasks()) {
      if (!t->setBased()) continue;
      tasks.names.push_back("active_" + t->name());
      set_based.push_back(t);
    }
    tasks.fill = [all = controller->tasks(), set_based](const TickRecord&, double* out) {
      for (const Task* t : all) *out++ = t->errorNorm();
      for (const Task* t : set_based) *out++ = t->activeCount();
    };
    blocks.push_back(std::move(tasks));
  }
  if (controller->guaranteeOn()) {
    blocks.push_back({{"joint_margin", "range_guard"}, [](const TickRecord& k, double* out) {
                        out[0] = k.joint_margin;
                        out[1] = k.range_guard_acted ? 1 : 0;
                      }});
  }
  return blocks;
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
    for (const std::string& n : b.names) header += (columns++ ? "," : "") + n;
  }
  file_ = std::make_unique<AtomicFile>(path_);
  file_->stream() << header << '\n';
  row_.assign(columns, 0.0);
  rows_ = std::make_unique<CsvRowWriter>(&file_->stream(), columns);
}

void RunLogWriter::onTick(const Plant&, const TickRecord& tick) {
  if (!file_ || tick.index % log_every_ != 0) return;
  double* out = row_.data();
  for (const LogColumns& b : blocks_) {
    b.fill(tick, out);
    out += b.names.size();
  }
  rows_->push(row_.data());  // formatted and written on the writer thread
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
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::runtime_error("'" + path + "': no column '" + name + "'; columns are: " + list);
}

std::vector<std::string> CsvLog::namesWithPrefix(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (n.rfind(prefix, 0) == 0) out.push_back(n);
  }
  return out;
}

CsvLog readCsvLog(const std::string& path) {
  // A log of a run an hour long at every tick is well under 4 GiB; a device or FIFO would hang.
  const std::string problem = inputFileProblem(path, 4ull << 30);
  if (!problem.empty() && problem != "does not exist") throw std::runtime_error("cannot read log '" + path + "': it " + problem);
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot open log '" + path + "': " + std::strerror(errno));
  }
  CsvLog log;
  log.path = path;
  std::string line;
  if (!std::getline(in, line) || trim(line).empty()) {
    throw std::runtime_error("log '" + path + "' is empty (expected a header line)");
  }
  log.names = splitCommas(trim(line));
  log.columns.assign(log.names.size(), {});
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = splitCommas(trim(line));
    if (fields.size() != log.names.size()) {
      throw std::runtime_error("log '" + path + "' line " + std::to_string(line_no) + ": " +
                               std::to_string(fields.size()) + " fields, header has " +
                               std::to_string(log.names.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double value = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || end == nullptr || *end != '\0') {
        throw std::runtime_error("log '" + path + "' line " + std::to_string(line_no) +
                                 ", column '" + log.names[i] + "': not a number: '" +
                                 fields[i] + "'");
      }
      log.columns[i].push_back(value);
    }
  }
  return log;
}

}  // namespace vmsim
