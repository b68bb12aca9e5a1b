#include "sim/distance_sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/model/kinematic_chain.h"
#include "sim/model/mujoco_model.h"

namespace vmsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool inSubtree(const mjModel* m, int b, int root) {
  for (; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return false;
}

int findNamed(const mjModel* m, mjtObj type, const std::string& name, const TaskConfig& t, const char* key) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id >= 0) return id;
  std::vector<std::string> names;
  const int count = type == mjOBJ_GEOM ? m->ngeom : m->nbody;
  for (int i = 0; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (n && *n) names.push_back(n);
  }
  const std::string near = nearestWord(name, names);
  throw ConfigError(t.where + ": key '" + key + "': " + (type == mjOBJ_GEOM ? "geom" : "body") + " '" +
                    clipForMessage(name) + "' not found" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; " + (type == mjOBJ_GEOM ? "geoms" : "bodies") + " are: " + objectNames(m, type));
}

}  // namespace

DistanceSensors::DistanceSensors(const Config& config, const Plant& plant) {
  const mjModel* m = plant.model();
  vehicle_body_ = plant.vehicle() ? plant.vehicle()->bodyId() : -1;
  const int root = vehicle_body_ >= 0 ? vehicle_body_ : m->jnt_bodyid[plant.armJointIds().front()];
  robot_body_.assign(static_cast<size_t>(m->nbody), 0);
  for (int b = 1; b < m->nbody; ++b) robot_body_[static_cast<size_t>(b)] = inSubtree(m, b, root);
  std::vector<int> seen(2, 0);
  for (const TaskConfig& t : config.tasks) {
    const TaskType type = t.params.type;
    if (type != TaskType::VehicleAltitude && type != TaskType::Obstacle) {
      task_sensor_.push_back(-1);
      continue;
    }
    Sensor s;
    s.altitude = type == TaskType::VehicleAltitude;
    const int n = ++seen[s.altitude ? 0 : 1];
    s.name = std::string(toString(type)) + (n > 1 ? "_" + std::to_string(n) : "");
    s.bound = t.params.bound;
    s.range = t.params.bound + t.params.margin;
    if (!s.altitude) {
      for (const std::string& g : t.geoms) s.obstacles.push_back(findNamed(m, mjOBJ_GEOM, g, t, "geoms"));
      for (const std::string& b : t.bodies) {
        const int id = findNamed(m, mjOBJ_BODY, b, t, "bodies");
        if (!robot_body_[static_cast<size_t>(id)]) {
          throw ConfigError(t.where + ": key 'bodies': body '" + b +
                            "' is not part of the robot (the arm or the vehicle)");
        }
        s.bodies.push_back(id);
      }
      if (t.bodies.empty()) {
        for (int b = 1; b < m->nbody; ++b) {
          if (robot_body_[static_cast<size_t>(b)] && m->body_geomnum[b] > 0) s.bodies.push_back(b);
        }
      }
      for (int b : s.bodies) {
        std::vector<int> geoms;
        for (int k = 0; k < m->body_geomnum[b]; ++k) geoms.push_back(m->body_geomadr[b] + k);
        s.body_geoms.push_back(geoms);
      }
    }
    const int rows = s.altitude ? 1 : static_cast<int>(s.bodies.size());
    task_sensor_.push_back(static_cast<int>(sensors_.size()));
    sensors_.push_back(s);
    SensedDistances r;
    r.d = Eigen::VectorXd::Constant(rows, kInf);
    r.J = Eigen::MatrixXd::Zero(rows, plant.nzeta());
    readings_.push_back(r);
  }
  Jp_.setZero(3, plant.nzeta());
}

int DistanceSensors::sensorOf(size_t task) const { return task < task_sensor_.size() ? task_sensor_[task] : -1; }

double DistanceSensors::smallest(int sensor) const {
  const Eigen::VectorXd& d = readings_[static_cast<size_t>(sensor)].d;
  return d.size() ? d.minCoeff() : kInf;
}

bool DistanceSensors::exactClearancesOnly(const mjModel* m) const {
  const auto exact = [m](int g) { return m->geom_type[g] == mjGEOM_SPHERE || m->geom_type[g] == mjGEOM_CAPSULE; };
  for (const Sensor& s : sensors_) {
    if (s.altitude || !std::all_of(s.obstacles.begin(), s.obstacles.end(), exact)) return false;
    for (const std::vector<int>& geoms : s.body_geoms)
      if (!std::all_of(geoms.begin(), geoms.end(), exact)) return false;
  }
  return true;
}

double DistanceSensors::altitudeLowerBound(const mjModel* m, const mjData* d, double moved) const {
  const Eigen::Map<const Eigen::Vector3d> origin(d->xpos + 3 * vehicle_body_);
  double nearest = kInf;
  for (int g = 0; g < m->ngeom; ++g) {
    if (robot_body_[static_cast<size_t>(m->geom_bodyid[g])]) continue;
    const Eigen::Map<const Eigen::Vector3d> centre(d->geom_xpos + 3 * g);
    double dist = 0;
    if (m->geom_type[g] == mjGEOM_PLANE) {  // its normal: the frame's z axis (column 2 of xmat)
      const Eigen::Vector3d normal(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]);
      dist = std::abs(normal.dot(origin - centre));
    } else {
      dist = (origin - centre).norm() - m->geom_rbound[g];
    }
    nearest = std::min(nearest, dist);
  }
  return nearest - moved;
}

void DistanceSensors::measure(Plant* plant, const mjData* d, bool jacobians) {
  for (size_t i = 0; i < sensors_.size(); ++i) {
    if (sensors_[i].altitude)
      measureAltitude(plant, d, jacobians, &readings_[i]);
    else
      measureClearance(plant, d, sensors_[i], jacobians, &readings_[i]);
  }
}

void DistanceSensors::measureAltitude(Plant* plant, const mjData* d, bool jacobians, SensedDistances* out) {
  const mjModel* m = plant->model();
  const Eigen::Vector3d origin(d->xpos[3 * vehicle_body_], d->xpos[3 * vehicle_body_ + 1],
                               d->xpos[3 * vehicle_body_ + 2]);
  mjtNum point[3] = {origin.x(), origin.y(), origin.z()};
  const mjtNum down[3] = {0, 0, -1};
  double travelled = 0;
  out->d[0] = kInf;
  for (int cast = 0; cast < 64; ++cast) {  // past the robot's own geoms, one at a time
    int geom = -1;
    const mjtNum h = mj_ray(m, d, point, down, nullptr, 1, -1, &geom);
    if (h < 0 || geom < 0) break;
    if (!robot_body_[static_cast<size_t>(m->geom_bodyid[geom])]) {
      out->d[0] = travelled + h;
      break;
    }
    const double step = h + 1e-9;
    travelled += step;
    point[2] -= step;
  }
  if (!jacobians) return;
  plant->pointJacobian(d, vehicle_body_, origin, Jp_);
  out->J.row(0) = Jp_.row(2);  // d_dot = e_z^T v(origin): over level ground
}

void DistanceSensors::measureClearance(Plant* plant, const mjData* d, const Sensor& s, bool jacobians,
                                       SensedDistances* out) {
  const mjModel* m = plant->model();
  mjContact con[mjMAXCONPAIR];
  for (size_t r = 0; r < s.bodies.size(); ++r) {
    double best = kInf;
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    for (int g : s.body_geoms[r]) {
      for (int o : s.obstacles) {
        const bool swap = m->geom_type[g] > m->geom_type[o];  // the functions take type1 <= type2
        const int a = swap ? o : g, b = swap ? g : o;
        const mjfCollision f = mjCOLLISIONFUNC[m->geom_type[a]][m->geom_type[b]];
        if (!f) continue;
        const int found = f(m, d, con, a, b, s.range);
        for (int c = 0; c < found; ++c) {
          if (!(con[c].dist < best)) continue;
          best = con[c].dist;
          const Eigen::Vector3d normal(con[c].frame[0], con[c].frame[1], con[c].frame[2]);  // from a towards b
          n = swap ? Eigen::Vector3d(-normal) : normal;  // from the robot towards the obstacle
          const Eigen::Vector3d mid(con[c].pos[0], con[c].pos[1], con[c].pos[2]);
          p = mid - 0.5 * best * n;  // the robot's surface point
        }
      }
    }
    out->d[static_cast<Eigen::Index>(r)] = best < s.range ? best : kInf;
    if (!jacobians) continue;
    if (!(best < s.range)) {
      out->J.row(static_cast<Eigen::Index>(r)).setZero();
      continue;
    }
    plant->pointJacobian(d, s.bodies[r], p, Jp_);
    out->J.row(static_cast<Eigen::Index>(r)).noalias() = -n.transpose() * Jp_;
  }
}

}  // namespace vmsim
