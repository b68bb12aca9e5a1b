#include "sim/vehicles/vehicle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/config/config_error.h"
#include "sim/model/mujoco_model.h"
#include "sim/vehicles/floating_base.h"
#include "sim/vehicles/wheeled_base.h"

namespace vmsim {

Vehicle::Vehicle(const mjModel* m, const VehicleConfig& v, SimMode mode, VehicleType type,
                 const std::vector<NuDof>& dofs, std::string nu_meaning)
    : type_(type), dynamic_(mode == SimMode::Dynamic), nu_meaning_(std::move(nu_meaning)) {
  for (const NuDof& n : dofs) {
    nu_names_.push_back(n.name);
    nu_log_names_.push_back(n.log_name);
    nu_units_.push_back(n.unit);
  }
  const std::string& name = v.body;
  body_id_ = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body_id_ < 0)
    throw KeyError("vehicle.body", "body '" + name + "' not found; bodies are: " + objectNames(m, mjOBJ_BODY));
  for (int k = 0; k < m->body_jntnum[body_id_]; ++k) {
    const int j = m->body_jntadr[body_id_] + k;
    if (m->jnt_type[j] == mjJNT_FREE) joint_id_ = j;
  }
  if (joint_id_ < 0 || m->body_parentid[body_id_] != 0) {
    throw KeyError("vehicle.body",
                   "body '" + name + "' needs a free joint (<freejoint/>) and must be a child of the world body");
  }
  qposadr_ = m->jnt_qposadr[joint_id_];
  dofadr_ = m->jnt_dofadr[joint_id_];
  own_joints_.push_back(joint_id_);
}

void Vehicle::keepDofs(const std::vector<int>& index) {
  std::vector<std::string> names, log_names, units;
  for (int i : index) {
    names.push_back(nu_names_[static_cast<size_t>(i)]);
    log_names.push_back(nu_log_names_[static_cast<size_t>(i)]);
    units.push_back(nu_units_[static_cast<size_t>(i)]);
  }
  nu_names_ = names;
  nu_log_names_ = log_names;
  nu_units_ = units;
}

Eigen::Vector3d Vehicle::position(const mjData* d) const {
  const mjtNum* q = d->qpos + qposadr_;
  return Eigen::Vector3d(q[0], q[1], q[2]);
}

Eigen::Matrix3d Vehicle::rotation(const mjData* d) const {
  const mjtNum* q = d->qpos + qposadr_ + 3;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

Vector6d Vehicle::pose(const mjData* d) const { return vehiclePose(position(d), rotation(d)); }

void Vehicle::setPose(mjData* d, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) const {
  mjtNum* q = d->qpos + qposadr_;
  const Eigen::Quaterniond quat = Eigen::Quaterniond(R).normalized();
  q[0] = p.x();
  q[1] = p.y();
  q[2] = p.z();
  q[3] = quat.w();
  q[4] = quat.x();
  q[5] = quat.y();
  q[6] = quat.z();
}

double VehicleSummary::field(const std::string& name) const {
  for (const auto& [n, v] : fields) {
    if (n == name) return v;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

LogColumns Vehicle::logColumns() const {
  LogColumns c;
  for (const char* a : {"x", "y", "z"})
    c.add(std::string("vehicle_") + a, "m", "vehicle body origin, world frame (eta)");
  for (const char* a : {"qw", "qx", "qy", "qz"}) {
    c.add(std::string("vehicle_") + a, "",
          "vehicle body orientation, unit quaternion (w, x, y, z) of its free joint, world frame");
  }
  for (const char* a : {"roll", "pitch", "yaw"}) {
    c.add(std::string("vehicle_") + a, "rad", "vehicle orientation, R = Rz(yaw) Ry(pitch) Rx(roll) (eta)");
  }
  for (int k = 0; k < nnu(); ++k) {
    c.add("nu_" + nu_log_names_[static_cast<size_t>(k)], nu_units_[static_cast<size_t>(k)], nu_meaning_);
  }
  c.fill = [this](const TickRecord& k, double* out) {
    const Vector6d eta = pose(k.data);
    for (int a = 0; a < 3; ++a) *out++ = eta[a];
    for (int a = 3; a < 7; ++a) *out++ = k.data->qpos[qposadr_ + a];
    for (int a = 3; a < 6; ++a) *out++ = eta[a];
    Eigen::Map<Eigen::VectorXd> nu(out, nnu());
    measuredNu(k.data, nu);
  };
  return c;
}

void Vehicle::startRun(const mjData* d) {
  last_ref_ = referencePoint(d);
  distance_ = 0;
  peak_slip_ = 0;
  onStartRun();
}

void Vehicle::sampleTick(const mjData* d) {
  samplePhysicsStep(d);
  const Eigen::Vector3d ref = referencePoint(d);
  distance_ += (ref - last_ref_).norm();
  last_ref_ = ref;
  onTick();
}

void Vehicle::samplePhysicsStep(const mjData* d) {
  peak_slip_ = std::max(peak_slip_, std::abs(lateralSlip(d)));
  onPhysicsStep();
}

VehicleSummary Vehicle::summary(const mjData* d, bool locked) const {
  VehicleSummary s;
  s.present = true;
  s.type = type_;
  s.locked = locked;
  s.final_pose = pose(d);
  s.distance = distance_;
  return s;
}

std::unique_ptr<Vehicle> makeVehicle(const mjModel* m, const VehicleConfig& v, SimMode mode) {
  switch (v.type) {
    case VehicleType::None: return nullptr;
    case VehicleType::Floating: return std::make_unique<FloatingBase>(m, v, mode);
    case VehicleType::Wheeled: return std::make_unique<WheeledBase>(m, v, mode);
  }
  return nullptr;
}

}  // namespace vmsim
