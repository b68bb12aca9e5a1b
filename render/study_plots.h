// The figures a task-priority or vehicle study asks for, each drawn only where the run has
// what it shows (columns by name, see sim/log/run_log.cc):
//   tasks    a stack of more than one level (err_<task> columns): each level's error norm on a
//            log axis, one panel per unit (m: the ee task in position space; rad: joint ranges,
//            posture, vehicle attitude and heading; the pose ee task and the manipulability
//            task on their own), and the activations of the set-based tasks (activation_<task>
//            in [0, 1], or the count of active rows of an older log's active_<task>)
//   joints   a run with controlled arm joints (q_<joint>): one panel per joint, its position
//            against the range band of the model, the joint_limits task's margin zones shaded
//            (bands only where config.effective.yaml and the model still load)
//   vehicle  a moving base (vehicle_x .. vehicle_yaw vary): position, attitude, altitude
//            (where the log has an `altitude` column), measured nu against commanded zeta
//   effort   dynamic mode (tau_<joint>, thrust_<thruster>, wrench_<axis>, wheel_cmd_<wheel>):
//            joint torques (forces), each thruster's thrust, the thrusters' body wrench and the
//            wheel commands, one panel per kind and unit, the model's limits (actuator force or
//            control ranges, low_level.torque_limit, a thruster's gain x ctrlrange) as dashed lines
#pragma once

#include <map>
#include <string>
#include <vector>

#include "render/plots.h"
#include "sim/log/run_log.h"

namespace vmsim::render {

// What the figures take from the run's model: per controlled arm joint its range (lo > hi:
// unlimited) and the joint_limits task's margin (0: no such task); per effort column the
// magnitude of its limit (and of its negative one where they differ).
struct RunModelInfo {
  struct Joint {
    std::string name;
    double lo = 1, hi = 0, margin = 0;
  };
  std::vector<Joint> joints;
  std::map<std::string, double> effort_limit;  // "tau_a1" -> 87 [N m]: drawn at +-87
  std::map<std::string, double> effort_lower;  // where the negative limit differs: "thrust_t1" -> 40 [N]
};

// Read from <run_dir>/config.effective.yaml and the model it names; empty where either does
// not load (the figures then draw without bands and limits).
RunModelInfo runModelInfo(const std::string& run_dir);

// The unit of a stack level's error from its task name (err_<name>; a repeated type has
// a suffix _2, _3, ...): "m", "rad", or "" (mixed or unitless). `ee_space` is summary.json's "task".
std::string taskErrorUnit(const std::string& task, const std::string& ee_space);

// The figures that apply to the log, by name ("tasks", "joints", "vehicle", "effort"), in
// that order. `units(column)`: the unit of a log column (render/run_plots.h columnUnit).
std::vector<std::pair<std::string, Figure>> studyFigures(const CsvLog& log, const RunModelInfo& model,
                                                         const std::string& ee_space,
                                                         const std::map<std::string, std::string>& units);

}  // namespace vmsim::render
