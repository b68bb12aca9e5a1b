#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/inspect_report.h"
#include "core/config/config.h"
#include "sim/model/model_report.h"

namespace vmsim::app {
namespace {

struct InspectArgs {
  std::string config;
  std::vector<std::string> sets;
  std::vector<double> q;
  bool json = false;
};

// MODEL.xml / MODEL.urdf (any case) is a model file; anything else an experiment config.
bool isModelFile(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext == ".xml" || ext == ".urdf" || ext == ".mjcf";
}

int runInspectCommand(const InspectArgs& a) {
  if (isModelFile(a.config)) {
    if (!a.sets.empty() || !a.q.empty())
      throw std::invalid_argument("--set and --q need an experiment config, not a model file");
    const nlohmann::ordered_json report = modelReport(loadModelFile(a.config), a.config);
    std::cout << (a.json ? report.dump(2) + "\n" : modelReportText(report));
    return kExitOk;
  }
  const Inspection inspection = inspectConfig(loadConfigFile(a.config, a.sets), a.q);
  if (a.json)
    std::cout << inspectionJson(inspection).dump(2) << "\n";
  else
    printInspection(std::cout, inspection, a.config);
  return kExitOk;
}

}  // namespace

CommandRunner addInspectCommand(CLI::App& app) {
  auto a = std::make_shared<InspectArgs>();
  CLI::App* cmd =
      app.add_subcommand("inspect",
                         "Show DOFs, vehicle pose, end-effector pose, the 6 x n Jacobian over zeta = [nu; q_arm_dot] "
                         "(world frame, linear rows first, named columns), singular values and manipulability; "
                         "or, given a model file (.xml MJCF, .urdf), what vmsim reads from it");
  cmd->add_option("config", a->config,
                  "Experiment config (YAML), or a model file MODEL.xml | MODEL.urdf (no config needed)")
      ->required()
      ->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key (as for run)");
  cmd->add_option("--q", a->q,
                  "Arm configuration, comma-separated (one value per arm joint; default: model.q0). "
                  "The vehicle pose is set with --set vehicle.eta0=[x,y,z,roll,pitch,yaw]")
      ->delimiter(',');
  cmd->add_flag("--json", a->json, "Print JSON instead of text");
  return [a] { return guarded("inspect", [a] { return runInspectCommand(*a); }); };
}

}  // namespace vmsim::app
