#include "sim/plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config/config_where.h"
#include "core/io/number_format.h"
#include "core/kinematics/rotation.h"
#include "sim/drives/arm_drive.h"
#include "sim/model/kinematic_chain.h"
#include "sim/model/model_cache.h"
#include "sim/model/model_file.h"
#include "sim/model/model_joint_ranges.h"
#include "sim/vehicles/buoyancy.h"

namespace vmsim {

namespace {

// The key that named the model, for messages about what the model lacks.
const char* modelKey(const Config& c) { return c.model.mjcf_path.empty() ? "model.dh" : "model.mjcf"; }

// The model readers' and the vehicles' KeyError as the config's error at the line of its key,
// or of `fallback` when the file does not give the key (a default).
template <class F>
auto withKeyLines(const Config& c, const std::string& model_name, const char* fallback, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const KeyError& e) {
    throw ConfigError(describeKeyOr(c, e.key(), fallback) + ": " + e.what() + " (in " + model_name + ")");
  }
}

}  // namespace

Plant::Plant(const Config& c, const LoadedModel* compiled, ModelCache* recycle) {
  RunBuffers recycled;
  if (recycle && compiled) {
    recycled = recycle->takeBuffers(compiled);
    recycle_ = recycle;
    compiled_ = compiled;
  }
  loadModel(c, compiled, &recycled);
  const std::string model_name =
      c.model.mjcf_path.empty() ? "the MJCF generated from the DH table " + c.model.dh_source : c.model.mjcf_path;
  mjModel* m = model_.get();
  m->opt.timestep = c.sim.timestep;
  environment_ = c.environment;
  setCurrent(0.0);
  if (c.sim.mode == SimMode::Dynamic && m->opt.integrator == mjINT_RK4) {
    throw ConfigError(c.describeKey("sim.mode") +
                      ": dynamic mode needs the MJCF integrator Euler or implicit "
                      "(it splits mj_step into mj_step1/mj_step2); " +
                      model_name + " uses RK4");
  }
  makeData(&recycled);
  keyframe_ = withKeyLines(c, model_name, modelKey(c),
                           [&] { return chooseKeyframe(m, c.model.keyframe, !c.model.q0.empty()); });
  applyKeyframe(m, data_.get(), keyframe_);  // before buoyancy: a reset clears xfrc_applied
  applyBuoyancy(m, data_.get());             // fluid models only (sim/vehicles/buoyancy.h)
  ee_ = withKeyLines(c, model_name, modelKey(c),
                     [&] { return std::make_unique<EndEffector>(m, endEffectorSpec(c.model)); });
  site_id_ = ee_->siteId();
  const int target_body = mj_name2id(m, mjOBJ_BODY, "target");
  if (target_body >= 0) target_mocap_ = m->body_mocapid[target_body];
  vehicle_ = withKeyLines(c, model_name, "vehicle.type", [&] { return makeVehicle(m, c.vehicle, c.sim.mode); });
  locked_ = c.vehicle.lock;
  if (c.model.joints.empty()) {
    chainArmJoints(c, model_name);
  } else {
    namedArmJoints(c, model_name);
  }
  indexArmJoints();
  setInitialState(c);
  jacp_.resize(3, m->nv);
  point_twist_.setZero(6, nnu());
  jacr_.resize(3, m->nv);
  qvel_tmp_.assign(static_cast<size_t>(m->nv), 0.0);
  mode_ = c.sim.mode;
  if (mode_ == SimMode::Dynamic) {
    // One drive of the arm joints: the torque loop or the model's own actuators.
    drive_ = std::make_unique<ArmDrive>(
        c.low_level, this,
        planDrive(m, arm_joint_ids_, vehicleActuators(), c.low_level.drive, c.describeKey("low_level.drive")));
  }
  arm_cmd_.setZero(armDof());
  nu_cmd_.setZero(nnu());
  mj_forward(m, data_.get());
  if (vehicle_) vehicle_->startRun(data_.get());
}

void Plant::loadModel(const Config& c, const LoadedModel* compiled, RunBuffers* recycled) {
  if (compiled) {
    if (recycled->model) {  // a copy of the same compiled model: the same sizes
      mj_copyModel(recycled->model.get(), compiled->model.get());
      model_ = std::move(recycled->model);
    } else {
      model_ = copyModel(compiled->model.get());
    }
    model_warnings_ = compiled->warnings;
    return;
  }
  LoadedModel lm = loadConfigModel(c);
  model_ = std::move(lm.model);
  model_warnings_ = std::move(lm.warnings);
}

EndEffectorSpec Plant::endEffectorSpec(const ModelConfig& mc) {
  EndEffectorSpec spec;
  spec.site = mc.site;
  spec.site_given = mc.site_given;
  spec.body = mc.body;
  spec.offset = Eigen::Vector3d(mc.offset[0], mc.offset[1], mc.offset[2]);
  return spec;
}

bool Plant::isVehicleJoint(int j) const {
  if (!vehicle_) return false;
  const std::vector<int>& own = vehicle_->ownJoints();
  return std::find(own.begin(), own.end(), j) != own.end();
}

namespace {

// Without a vehicle: the body on a free joint that carries the end effector, or -1. The run
// would treat it as a fixed base, silently: the user must say what it is.
int freeBaseCarrying(const mjModel* m, int body) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    for (int k = 0; k < m->body_jntnum[b]; ++k) {
      if (m->jnt_type[m->body_jntadr[b] + k] == mjJNT_FREE) return b;
    }
  }
  return -1;
}

}  // namespace

// The chain from the world (or the vehicle body) to the end effector's body.
void Plant::chainArmJoints(const Config& c, const std::string& model_name) {
  const mjModel* m = model_.get();
  const int free_base = vehicle_ ? -1 : freeBaseCarrying(m, ee_->bodyId());
  if (free_base > 0 && !c.gives("vehicle.type")) {
    const std::string body = bodyName(m, free_base);
    throw ConfigError(
        c.describeKey("vehicle.type") + ": the end effector is carried by body '" + body + "' of " + model_name +
        ", which has a free joint (a vehicle); set vehicle.type: floating (a hull or a "
        "free-flyer) or wheeled (a ground base) with vehicle.body: " +
        body + ", or vehicle.type: none to treat it as a fixed base (its free joint is then not controlled)");
  }
  const int root = vehicle_ ? vehicle_->bodyId() : 0;
  try {
    for (int j : chainJoints(m, root, ee_->bodyId())) {
      if (!isVehicleJoint(j)) arm_joint_ids_.push_back(j);
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(describeKeyOr(c, c.model.body.empty() ? "model.site" : "model.body", modelKey(c)) +
                      ": the end effector (" + ee_->describe() + ") is not carried by the vehicle body '" +
                      c.vehicle.body + "' (" + e.what() + ")");
  }
  if (arm_joint_ids_.empty()) {
    throw ConfigError(c.describeKey(modelKey(c)) + ": " + model_name +
                      " has no hinge or slide joints on the path from " +
                      (vehicle_ ? "the vehicle body '" + c.vehicle.body + "'" : std::string("the world")) +
                      " to the end effector (" + ee_->describe() + "); joints are: " + objectNames(m, mjOBJ_JOINT) +
                      " (set model.joints, model.site or model.body)");
  }
  std::vector<int> excluded = arm_joint_ids_;
  if (vehicle_) excluded.insert(excluded.end(), vehicle_->ownJoints().begin(), vehicle_->ownJoints().end());
  uncontrolled_ = jointsOffChain(m, arm_joint_ids_, excluded);
}

void Plant::namedArmJoints(const Config& c, const std::string& model_name) {
  const mjModel* m = model_.get();
  for (const std::string& name : c.model.joints) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) {
      throw ConfigError(c.describeKey("model.joints") + ": joint '" + name + "' not found in " + model_name +
                        "; joints are: " + objectNamesNear(m, mjOBJ_JOINT, name));
    }
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw ConfigError(c.describeKey("model.joints") + ": joint '" + name + "' is not a hinge or slide joint");
    }
    if (isVehicleJoint(j)) {
      throw ConfigError(c.describeKey("model.joints") + ": joint '" + name +
                        "' belongs to the vehicle (a wheel), not the arm");
    }
    arm_joint_ids_.push_back(j);
  }
}

void Plant::indexArmJoints() {
  const mjModel* m = model_.get();
  if (vehicle_ && !locked_) dof_names_ = vehicle_->nuNames();
  for (int j : arm_joint_ids_) {
    arm_qposadr_.push_back(m->jnt_qposadr[j]);
    arm_dofadr_.push_back(m->jnt_dofadr[j]);
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    arm_names_.push_back(n && *n ? n : "joint" + std::to_string(j));
    dof_names_.push_back(arm_names_.back());
  }
}

// After the keyframe: vehicle.eta0, then model.q0.
void Plant::setInitialState(const Config& c) {
  if (vehicle_ && !c.vehicle.eta0.empty()) {
    const std::vector<double>& e = c.vehicle.eta0;
    vehicle_->setPose(data_.get(), Eigen::Vector3d(e[0], e[1], e[2]), rotationFromRpy(e[3], e[4], e[5]));
  }
  if (vehicle_) {
    lock_qpos_.assign(data_->qpos + vehicle_->freeQposAdr(), data_->qpos + vehicle_->freeQposAdr() + 7);
  }
  if (!c.model.q0.empty()) {
    if (c.model.q0.size() != arm_qposadr_.size()) {
      throw ConfigError(c.describeKey("model.q0") + ": " + std::to_string(c.model.q0.size()) + " values given for " +
                        std::to_string(arm_qposadr_.size()) + " controlled joints");
    }
    setArmPositions(Eigen::Map<const Eigen::VectorXd>(c.model.q0.data(), static_cast<Eigen::Index>(c.model.q0.size())));
  }
  checkInitialState(c);
}

// Where the initial positions came from, for messages: model.q0, the keyframe, or qpos0.
std::string Plant::initialStateSource(const Config& c) const {
  if (!c.model.q0.empty()) return c.describeKey("model.q0");
  const std::string model =
      c.model.mjcf_path.empty() ? "the MJCF generated from " + c.model.dh_source : c.model.mjcf_path;
  if (keyframe_.id >= 0) {
    return (c.gives("model.keyframe") ? c.describeKey("model.keyframe") : c.describeKey(c.model.file_key)) +
           ": keyframe '" + keyframe_.name + "' of " + model;
  }
  return c.describeKey(c.model.file_key) + ": the initial state (qpos0) of " + model;
}

// Every position finite, and every controlled joint inside its range: a start outside it (a
// q0 in degrees, a keyframe of another model) would run with the range guarantee undone.
void Plant::checkInitialState(const Config& c) const {
  const mjModel* m = model_.get();
  for (int j = 0; j < m->njnt; ++j) {
    const int n = m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
    for (int i = 0; i < n; ++i) {
      const double q = data_->qpos[m->jnt_qposadr[j] + i];
      if (!std::isfinite(q)) {
        throw ConfigError(initialStateSource(c) + ": joint '" + jointName(m, j) + "' starts at " + formatNumber(q) +
                          "; positions must be finite numbers");
      }
    }
  }
  const JointRanges ranges = armRanges();
  for (int i = 0; i < armDof(); ++i) {
    const double q = data_->qpos[arm_qposadr_[static_cast<size_t>(i)]], lo = ranges.lo[i], hi = ranges.hi[i];
    if (!ranges.limited(i) || (q >= lo - 1e-9 * (hi - lo) && q <= hi + 1e-9 * (hi - lo))) continue;
    const bool hinge = m->jnt_type[arm_joint_ids_[static_cast<size_t>(i)]] == mjJNT_HINGE;
    const double as_radians = q * M_PI / 180.0;
    const bool degrees = hinge && std::abs(q) > M_PI && as_radians >= lo && as_radians <= hi;
    throw ConfigError(initialStateSource(c) + ": joint '" + arm_names_[static_cast<size_t>(i)] + "' starts at " +
                      formatNumber(q) + (hinge ? " rad" : " m") + ", outside its range [" + formatNumber(lo) + ", " +
                      formatNumber(hi) + "]" +
                      (degrees ? " (degrees? " + formatNumber(q) + " deg is " + formatNumber(as_radians) +
                                     " rad, inside the range; vmsim takes radians)"
                               : ""));
  }
}

void Plant::makeData(RunBuffers* recycled) {
  if (!recycled->data) {
    data_.reset(mj_makeData(model_.get()));
    if (!data_) throw std::runtime_error("mj_makeData failed (out of memory?)");
    return;
  }
  // mj_makeData is the allocation and then mj_resetData: every field as new; the stack is
  // scratch MuJoCo writes before it reads (tests/sim/model/model_cache_test.cc).
  data_ = std::move(recycled->data);
  mj_resetData(model_.get(), data_.get());
}

Plant::~Plant() {
  if (!recycle_) return;
  try {
    recycle_->giveBack(compiled_, {std::move(model_), std::move(data_)});
  } catch (...) {  // out of memory for the list: the buffers are freed instead
  }
}

const DrivePlan* Plant::drivePlan() const { return drive_ ? &drive_->plan() : nullptr; }

JointRanges Plant::armRanges() const { return modelJointRanges(model_.get(), arm_joint_ids_); }

Eigen::VectorXd Plant::armPositions() const {
  Eigen::VectorXd q(armDof());
  for (int i = 0; i < armDof(); ++i) q[i] = data_->qpos[arm_qposadr_[static_cast<size_t>(i)]];
  return q;
}

void Plant::setArmPositions(const Eigen::VectorXd& q) {
  for (int i = 0; i < armDof(); ++i) data_->qpos[arm_qposadr_[static_cast<size_t>(i)]] = q[i];
  refreshKinematics();
}

Frame Plant::endEffector() const { return ee_->frame(data_.get()); }

std::vector<int> Plant::vehicleActuators() const {
  std::vector<int> out;
  if (!vehicle_) return out;
  const mjModel* m = model_.get();
  const std::vector<int>& own = vehicle_->ownJoints();
  for (int a = 0; a < m->nu; ++a) {
    const int trn = m->actuator_trntype[a], id = m->actuator_trnid[2 * a];
    const bool joint =
        (trn == mjTRN_JOINT || trn == mjTRN_JOINTINPARENT) && std::find(own.begin(), own.end(), id) != own.end();
    const bool site = trn == mjTRN_SITE && m->site_bodyid[id] == vehicle_->bodyId();
    if (joint || site) out.push_back(a);
  }
  return out;
}

void Plant::jacobian(Matrix6Xd* J) {
  const mjModel* m = model_.get();
  ee_->jacobian(m, data_.get(), jacp_.data(), jacr_.data());
  J->resize(6, nzeta());
  const int nv_veh = nnu();
  if (nv_veh > 0) vehicle_->columns(data_.get(), endEffector().p, J->leftCols(nv_veh));
  for (int i = 0; i < armDof(); ++i) {
    const int dof = arm_dofadr_[static_cast<size_t>(i)];
    J->col(nv_veh + i) << jacp_.col(dof), jacr_.col(dof);
  }
}

void Plant::pointJacobian(const mjData* d, int body, const Eigen::Vector3d& p, Eigen::Ref<Eigen::Matrix3Xd> Jp) {
  const mjModel* m = model_.get();
  const mjtNum point[3] = {p.x(), p.y(), p.z()};
  mj_jac(m, d, jacp_.data(), nullptr, point, body);
  const int nv_veh = nnu();
  if (nv_veh > 0) {
    point_twist_.resize(6, nv_veh);
    vehicle_->columns(d, p, point_twist_);
    Jp.leftCols(nv_veh) = point_twist_.topRows<3>();
  }
  for (int i = 0; i < armDof(); ++i) Jp.col(nv_veh + i) = jacp_.col(arm_dofadr_[static_cast<size_t>(i)]);
}

void Plant::showTarget(const TargetState& s) {
  if (target_mocap_ < 0) return;
  mjtNum* p = data_->mocap_pos + 3 * target_mocap_;
  mjtNum* q = data_->mocap_quat + 4 * target_mocap_;
  const Eigen::Quaterniond quat(s.R);
  p[0] = s.p.x();
  p[1] = s.p.y();
  p[2] = s.p.z();
  q[0] = quat.w();
  q[1] = quat.x();
  q[2] = quat.y();
  q[3] = quat.z();
}

void Plant::integrateKinematic(const Eigen::VectorXd& zeta, double dt) {
  movePositions(zeta, dt);
  refreshKinematics();
}

void Plant::movePositions(const Eigen::VectorXd& zeta, double dt) {
  const mjModel* m = model_.get();
  std::fill(qvel_tmp_.begin(), qvel_tmp_.end(), 0.0);
  const int nv_veh = nnu();
  for (int i = 0; i < armDof(); ++i)
    qvel_tmp_[static_cast<size_t>(arm_dofadr_[static_cast<size_t>(i)])] = zeta[nv_veh + i];
  // Hinge and slide joints: q += q_dot dt is exact for a velocity held over dt. The vehicle's
  // joints get zero velocity here (their qpos is unchanged) ...
  mj_integratePos(m, data_->qpos, qvel_tmp_.data(), dt);
  for (int i = 0; i < m->nv; ++i) data_->qvel[i] = qvel_tmp_[static_cast<size_t>(i)];
  // ... and then move by the vehicle's own exact model (a locked vehicle stays).
  if (nv_veh > 0) vehicle_->integrateKinematic(m, data_.get(), zeta.head(nv_veh), dt);
  data_->time += dt;
  step1_done_ = false;
}

void Plant::beginTick(const TargetState& target) {
  showTarget(target);
  if (mode_ == SimMode::Dynamic) {
    mj_step1(model_.get(), data_.get());
    step1_done_ = true;
  } else {
    refreshKinematics();
  }
  if (vehicle_) vehicle_->sampleTick(data_.get());
}

namespace {

// MuJoCo's instability warnings (mj_checkPos/Vel/Acc reset mjData when they fire).
bool mujocoReportedInstability(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
         d->warning[mjWARN_BADQACC].number > 0;
}

}  // namespace

StepReport Plant::step(const Eigen::VectorXd& zeta, double dt) {
  StepReport r;
  if (mode_ == SimMode::Kinematic) {
    movePositions(zeta, dt);  // the kinematics: by the next beginTick
    return r;
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const double h = m->opt.timestep;
  const long steps = std::lround(dt / h);
  arm_cmd_ = zeta.tail(armDof());
  nu_cmd_ = zeta.head(nnu());
  r.unstable_time = d->time;  // MuJoCo resets d->time with the state when it is unstable
  for (long s = 0; s < steps && !r.unstable; ++s) {
    r.unstable_time = d->time;
    if (!step1_done_) mj_step1(m, d);
    step1_done_ = false;
    drive_->apply(this, arm_cmd_, h);
    if (nnu() > 0) vehicle_->applyDynamic(m, d, nu_cmd_, h);
    if (vehicle_) vehicle_->applyEnvironment(d);
    if (step_inputs_) step_inputs_->record(m, d);
    mj_step2(m, d);
    holdVehicle();  // locked: pin the free joint (no-op otherwise)
    setCurrent(d->time);
    if (vehicle_) vehicle_->samplePhysicsStep(d);
    ++r.physics_steps;
    r.unstable = mujocoReportedInstability(d);
  }
  return r;
}

void Plant::setCurrent(double t) {
  if (!environment_.given) return;
  const Eigen::Vector3d c = environment_.currentAt(t);
  for (int k = 0; k < 3; ++k) model_->opt.wind[k] = c[k];
}

void Plant::holdVehicle() {
  if (!vehicleLocked()) return;
  std::copy(lock_qpos_.begin(), lock_qpos_.end(), data_->qpos + vehicle_->freeQposAdr());
  std::fill(data_->qvel + vehicle_->freeDofAdr(), data_->qvel + vehicle_->freeDofAdr() + 6, 0.0);
}

void Plant::refreshKinematics() {
  step1_done_ = false;  // the state may have changed since beginTick's mj_step1
  mj_kinematics(model_.get(), data_.get());
  mj_comPos(model_.get(), data_.get());
}

bool Plant::stateIsFinite() const {
  const mjModel* m = model_.get();
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(data_->qpos[i])) return false;
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(data_->qvel[i])) return false;
  return data_->warning[mjWARN_BADQACC].number == 0;
}

}  // namespace vmsim
