// The choices of an experiment config: one enum plus one name table each. The schema's allowed
// values, the config parser, the factories (makeSolver, makeVehicle) and every printer
// (summary.json, reports, overlays) read these tables; no other file spells a choice's name.
// To add a choice value: add the enumerator and its row in the table below, then handle it
// where the compiler's -Wswitch points (the factory of that choice).
#pragma once

#include <cstddef>
#include <string>

namespace vmsim {

template <class E>
struct ChoiceName {
  E value;
  const char* name;  // as written in YAML and printed in outputs
};

// ChoiceTable<E>::names: every value of E with its name, in documentation order.
template <class E>
struct ChoiceTable;

// controller.method: the velocity solver J# (core/solver_*.h).
enum class SolverMethod { Inverse, Pinv, Transpose, Dls, Wdls, Sdls };
template <>
struct ChoiceTable<SolverMethod> {
  static constexpr ChoiceName<SolverMethod> names[] = {
      {SolverMethod::Inverse, "inverse"}, {SolverMethod::Pinv, "pinv"}, {SolverMethod::Transpose, "transpose"},
      {SolverMethod::Dls, "dls"},         {SolverMethod::Wdls, "wdls"}, {SolverMethod::Sdls, "sdls"}};
};

// task.space: what the resolved-rate controller controls (core/kinematics/task_space.h).
enum class TaskSpace { Position, Pose, Planar };
template <>
struct ChoiceTable<TaskSpace> {
  static constexpr ChoiceName<TaskSpace> names[] = {
      {TaskSpace::Position, "position"}, {TaskSpace::Pose, "pose"}, {TaskSpace::Planar, "planar"}};
};

// target.path: how the target moves (core/control/target.h).
enum class TargetPath { Static, Line, Circle, Figure8, Waypoints };
template <>
struct ChoiceTable<TargetPath> {
  static constexpr ChoiceName<TargetPath> names[] = {{TargetPath::Static, "static"},
                                                     {TargetPath::Line, "line"},
                                                     {TargetPath::Circle, "circle"},
                                                     {TargetPath::Figure8, "figure8"},
                                                     {TargetPath::Waypoints, "waypoints"}};
};

// target.orientation: fixed, or following the path tangent (core/control/target.h).
enum class OrientationMode { Fixed, Follow };
template <>
struct ChoiceTable<OrientationMode> {
  static constexpr ChoiceName<OrientationMode> names[] = {{OrientationMode::Fixed, "fixed"},
                                                          {OrientationMode::Follow, "follow"}};
};

// vehicle.type: the base carrying the arm (sim/vehicles/vehicle.h, docs/vehicles.md).
enum class VehicleType { None, Floating, Wheeled };
template <>
struct ChoiceTable<VehicleType> {
  static constexpr ChoiceName<VehicleType> names[] = {
      {VehicleType::None, "none"}, {VehicleType::Floating, "floating"}, {VehicleType::Wheeled, "wheeled"}};
};

// sim.mode: how zeta is applied (sim/plant.h: Plant::step).
enum class SimMode { Kinematic, Dynamic };
template <>
struct ChoiceTable<SimMode> {
  static constexpr ChoiceName<SimMode> names[] = {{SimMode::Kinematic, "kinematic"}, {SimMode::Dynamic, "dynamic"}};
};

// controller.priority: how a task stack is solved (core/control/task_priority.h).
enum class PriorityScheme { Recursive, SingularityRobust };
template <>
struct ChoiceTable<PriorityScheme> {
  static constexpr ChoiceName<PriorityScheme> names[] = {{PriorityScheme::Recursive, "recursive"},
                                                         {PriorityScheme::SingularityRobust, "singularity_robust"}};
};

// tasks[].type: one task of the stack (core/tasks/, core/config/task_config.h).
enum class TaskType {
  JointLimits,
  Ee,
  VehicleAttitude,
  VehicleHeading,
  Posture,
  Manipulability,
  VehicleAltitude,
  Obstacle
};
template <>
struct ChoiceTable<TaskType> {
  static constexpr ChoiceName<TaskType> names[] = {{TaskType::JointLimits, "joint_limits"},
                                                   {TaskType::Ee, "ee"},
                                                   {TaskType::VehicleAttitude, "vehicle_attitude"},
                                                   {TaskType::VehicleHeading, "vehicle_heading"},
                                                   {TaskType::Posture, "posture"},
                                                   {TaskType::Manipulability, "manipulability"},
                                                   {TaskType::VehicleAltitude, "vehicle_altitude"},
                                                   {TaskType::Obstacle, "obstacle"}};
};

// tasks[].activation: how a set-based task's rows enter the stack (core/tasks/inequality_task.h).
enum class ActivationMode { Smooth, Switch };
template <>
struct ChoiceTable<ActivationMode> {
  static constexpr ChoiceName<ActivationMode> names[] = {{ActivationMode::Smooth, "smooth"},
                                                         {ActivationMode::Switch, "switch"}};
};

// low_level.drive: what drives the controlled joints in dynamic mode (sim/model/drive_plan.h).
enum class LowLevelDrive { Auto, Actuators, Torque };
template <>
struct ChoiceTable<LowLevelDrive> {
  static constexpr ChoiceName<LowLevelDrive> names[] = {
      {LowLevelDrive::Auto, "auto"}, {LowLevelDrive::Actuators, "actuators"}, {LowLevelDrive::Torque, "torque"}};
};

// The name of a choice value ("unknown" for a value outside the table).
template <class E>
const char* choiceName(E value) {
  for (const ChoiceName<E>& c : ChoiceTable<E>::names) {
    if (c.value == value) return c.name;
  }
  return "unknown";
}

// Parses a name; returns false (out untouched) when it is not one of the table.
template <class E>
bool parseChoice(const std::string& text, E* out) {
  for (const ChoiceName<E>& c : ChoiceTable<E>::names) {
    if (text == c.name) {
      *out = c.value;
      return true;
    }
  }
  return false;
}

// The names joined by `separator`: "a|b|c" for the schema, "a, b, c" for messages.
template <class E>
std::string choiceList(const char* separator) {
  std::string out;
  for (const ChoiceName<E>& c : ChoiceTable<E>::names) {
    if (!out.empty()) out += separator;
    out += c.name;
  }
  return out;
}

inline const char* toString(SolverMethod v) { return choiceName(v); }
inline const char* toString(TaskSpace v) { return choiceName(v); }
inline const char* toString(TargetPath v) { return choiceName(v); }
inline const char* toString(OrientationMode v) { return choiceName(v); }
inline const char* toString(VehicleType v) { return choiceName(v); }
inline const char* toString(SimMode v) { return choiceName(v); }
inline const char* toString(PriorityScheme v) { return choiceName(v); }
inline const char* toString(TaskType v) { return choiceName(v); }
inline const char* toString(LowLevelDrive v) { return choiceName(v); }
inline const char* toString(ActivationMode v) { return choiceName(v); }

}  // namespace vmsim
