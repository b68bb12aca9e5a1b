#include "app/replay_paths.h"

#include <algorithm>
#include <cerrno>
#include <filesystem>

#include <unistd.h>

#include "core/config/config_error.h"
#include "render/run_plots.h"

namespace vmsim::app {
namespace fs = std::filesystem;

std::unique_ptr<OutputLock> lockRunDirForReading(const std::string& run_dir) {
  if (::access(run_dir.c_str(), W_OK) != 0 && (errno == EACCES || errno == EROFS)) return nullptr;
  return std::make_unique<OutputLock>(run_dir, "run directory");
}

std::vector<std::string> replayInputs(const std::string& run_dir, const Config& config) {
  std::vector<std::string> inputs;
  for (const char* name : {"config.effective.yaml", "log.csv", "summary.json", OutputLock::kFileName})
    inputs.push_back((fs::path(run_dir) / name).string());
  for (const std::string& model : {config.model.mjcf_path, config.model.dh_source}) {
    if (!model.empty()) inputs.push_back(model);
  }
  return inputs;
}

bool isVmsimOutputName(const std::string& path) {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"log.csv",     "summary.json", "config.effective.yaml", "video.mp4",
                                  ".vmsim.lock", ".vmsim-sweep", "results.csv",           "report.md",
                                  "sweep.json",  "timing.csv",   "progress.csv",          "progress.json"};
    std::vector<std::string> plots = render::runPlotNames();
    plots.push_back("error_norm");
    plots.push_back("path");
    for (const std::string& p : plots) {
      for (const char* ext : {".png", ".pdf", ".svg"}) n.push_back(p + ext);
    }
    return n;
  }();
  const fs::path p(path);
  const std::string name = p.filename().string();
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  return p.parent_path().filename() == "frames" && name.rfind("frame_", 0) == 0 && p.extension() == ".png";
}

void checkOutputPath(const std::string& option, const std::string& path, const std::vector<std::string>& inputs) {
  const std::string at = option + " " + path + ": ";
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ConfigError(at + "is a directory; give a file to write");
  for (const std::string& input : inputs) {
    if (fs::exists(path, ec) && fs::equivalent(path, input, ec)) {
      throw ConfigError(at + "is " + input + ", a file this command reads; give another file to write");
    }
  }
  if (isVmsimOutputName(path)) {
    throw ConfigError(at + "has the name of a file vmsim writes into a run or sweep directory (" +
                      fs::path(path).filename().string() +
                      "), which this command does not write; give another file name (e.g. keys.xml)");
  }
}

void checkReplayOut(const std::string& out, const std::string& run_dir) {
  if (sameDirectory(out, run_dir)) return;
  std::error_code ec;
  for (const char* name : {"log.csv", "summary.json", "config.effective.yaml"}) {
    const fs::path file = fs::path(out) / name;
    if (fs::exists(file, ec)) {
      throw ConfigError("--out " + out + ": holds another run's outputs (" + file.string() +
                        "), which a replay there would mix with the video of " + run_dir +
                        "; give a directory without a run, or leave --out out to write into " + run_dir);
    }
  }
}

bool sameDirectory(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace vmsim::app
