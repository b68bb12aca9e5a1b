// The typed experiment config, built from YAML validated against config_schema.h.
// Paths are resolved relative to the config file's directory.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "core/choices.h"
#include "core/config/config_schema.h"
#include "core/config/task_config.h"
#include "core/control/target.h"
#include "core/kinematics/dh.h"
#include "core/kinematics/task_space.h"
#include "core/solvers/solver.h"

namespace vmsim {

struct ModelConfig {
  std::string mjcf_path;                                // MJCF or URDF file, resolved; empty when built from a DH table
  std::string file_key = "model.mjcf";                  // the key that named it: model.mjcf | model.urdf
  std::vector<DhRow> dh;                                // non-empty when the arm comes from a DH table
  std::string dh_source;                                // where the DH table came from (for messages)
  DhConvention dh_convention = DhConvention::Standard;  // a DH table file's `convention:`
  std::string site = "ee";
  bool site_given = false;                // model.site set explicitly
  std::string body;                       // non-empty: the end effector is a point of this body
  std::vector<double> offset{0, 0, 0};    // [m] that point in the body frame
  std::vector<std::string> joints;        // empty = the chain from the world/vehicle to the end effector
  std::vector<double> q0;                 // empty = the keyframe's, else qpos0
  std::string keyframe;                   // empty = "home" if the model has one and q0 is empty
  std::vector<std::string> package_path;  // model.package_path, resolved: where package:// meshes are
};

struct SimConfig {
  SimMode mode = SimMode::Kinematic;
  double duration = 10.0;        // [s]
  double timestep = 0.002;       // [s]
  int control_every = 5;         // physics steps per control tick
  double divergence_error = 10;  // [m]
};

// The most physics steps one run may count: beyond 2^53 a double no longer counts steps
// exactly (t = k dt), and lround(duration / dt) overflowed to 0 ticks (a run of nothing).
constexpr double kMaxPhysicsSteps = 9007199254740992.0;  // 2^53

// The number of control ticks after t = 0: round(duration / (timestep * control_every)).
// Throws ConfigError naming the three keys when that or the physics steps exceed
// kMaxPhysicsSteps (or are not finite).
long controlTicks(const SimConfig& sim);

struct LowLevelConfig {
  LowLevelDrive drive = LowLevelDrive::Auto;
  double kv = 80.0;   // [1/s]
  double ki = 400.0;  // [1/s^2]
  bool gravity_compensation = true;
  double torque_limit = 1e9;
};

// The vehicle carrying the arm (docs/vehicles.md). q = [eta; q_arm], zeta = [nu; q_arm_dot].
struct VehicleConfig {
  VehicleType type = VehicleType::None;
  std::string body = "vehicle";           // body with the free joint
  bool lock = false;                      // remove nu from zeta and hold the vehicle still
  std::vector<double> eta0;               // [x y z roll pitch yaw] (m, rad); empty = MJCF
  std::vector<std::string> wheel_joints;  // wheeled: [left, right]
  double wheel_radius = 0;                // wheeled [m]; 0 = from the model
  double track_width = 0;                 // wheeled [m]; 0 = from the model
  double wheel_ki = 10;                   // wheeled, dynamic: wheel speed loop integral gain [1/s]
  double kv = 10;                         // floating, dynamic: body-twist loop gain [1/s]
  double ki = 25;                         // floating, dynamic: integral gain [1/s^2]
  std::vector<double> thruster_weights;   // floating, dynamic: allocation weights; empty = all 1
  std::vector<std::string> dofs;          // floating: commanded DOFs (surge .. yaw); empty = those B actuates
  double thruster_time_constant = 0;      // floating, dynamic: first-order thrust lag [s]
  double buoyancy_volume = 0;             // floating: displaced volume [m^3]; 0 = neutral (the model's)
  std::vector<double> buoyancy_center;    // floating: center of buoyancy, vehicle frame [m]; empty = COM
  bool hydrostatics() const { return buoyancy_volume > 0 || !buoyancy_center.empty(); }
};

// The water around the vehicle (docs/vehicles.md, "Current"): the current's velocity (world
// frame) c(t) = current + current_amplitude sin(2 pi t / current_period), the medium velocity
// of MuJoCo's fluid model (mjOption.wind).
struct EnvironmentConfig {
  Eigen::Vector3d current = Eigen::Vector3d::Zero();    // [m/s]
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  // [m/s]
  double period = 60;                                   // [s]
  bool given = false;                                   // current or amplitude non-zero: opt.wind set
  Eigen::Vector3d currentAt(double t) const;
};

struct ControllerConfig {
  SolverMethod method = SolverMethod::Dls;
  std::vector<double> gain{2.0};  // size 1 (scalar) or task dimension
  bool feedforward = true;
  bool open_loop = false;
  SolverOptions solver;
  std::vector<double> speed_limit{1e9};                 // size 1 (scalar) or number of DOFs
  PriorityScheme priority = PriorityScheme::Recursive;  // how the task stack is solved
  bool joint_limits = true;                             // the hard range guarantee (docs/task_priority.md)
};

struct Config {
  std::string source;    // the config file as given (or "<string>")
  std::string base_dir;  // directory that relative paths resolve against
  ModelConfig model;
  SimConfig sim;
  LowLevelConfig low_level;
  VehicleConfig vehicle;
  EnvironmentConfig environment;
  TaskSpace task = TaskSpace::Position;
  TargetSpec target;
  std::vector<TaskConfig> tasks;  // the `tasks:` stack, highest priority first; empty = default
  ControllerConfig controller;
  double settle_threshold = 0.01;  // [m]
  int log_every = 1;
  YAML::Node tree;       // the validated YAML tree, overrides applied (nodes keep their file marks)
  ValueOrigins origins;  // the file and the --set overrides, for messages

  // Where `key` was given: "file:line:col: key 'k'", "--set k=v: key 'k'", or
  // "file: key 'k' (default)" when the file does not give it.
  std::string describeKey(const std::string& key) const;
  // True when the file or a --set gives `key`.
  bool gives(const std::string& key) const;
  // The value of `key` as YAML text (flow style), the schema default when not given.
  std::string valueText(const std::string& key) const;
  std::vector<std::string> overrides;  // the --set "key=value" texts, in the order applied
};

// Loads, applies `overrides` ("key=value"), validates, and builds the typed config.
// Throws ConfigError with file:line, key, value and what is expected.
Config loadConfigFile(const std::string& path, const std::vector<std::string>& overrides = {});
Config loadConfigString(const std::string& yaml_text, const std::string& source_name, const std::string& base_dir,
                        const std::vector<std::string>& overrides = {});

// A DH table file's `convention:` (standard | modified; absent = standard).
DhConvention parseDhConvention(const YAML::Node& table_file, const std::string& where);

// The largest magnitude of a DH parameter (d, a, alpha, theta) or range bound [m | rad]: a
// length of 1e308 passed validation and the run's first step was not finite.
constexpr double kMaxDhMagnitude = 1e6;

// Reads a DH table file ({joints: [...]}) or an inline list of rows. Each row's error names
// its file:line; joint names (given, or "joint<i>" for a row without one) must be unique.
std::vector<DhRow> parseDhRows(const YAML::Node& rows, const std::string& where);

// The path of the config shipped as the default experiment (configs/default.yaml).
std::string defaultConfigPath();

}  // namespace vmsim
