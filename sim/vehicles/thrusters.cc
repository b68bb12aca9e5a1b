#include "sim/vehicles/thrusters.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "core/config/config_error.h"
#include "sim/model/kinematic_chain.h"

namespace vmsim {

const char* const kWrenchDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

namespace {

// Why actuator a on a site of the vehicle cannot be a thruster ("" when it can).
std::string notAThruster(const mjModel* m, int a) {
  if (m->actuator_trnid[2 * a + 1] >= 0) return "it has a refsite (a thruster pushes along its own site frame)";
  if (m->actuator_dyntype[a] != mjDYN_NONE)
    return "it has actuator dynamics (use vehicle.thruster_time_constant for a thrust lag)";
  if (m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] != mjBIAS_NONE)
    return "its force is not a fixed gain times ctrl (use <motor> or a <general> without bias)";
  if (m->actuator_gainprm[a * mjNGAIN] == 0) return "its gain is 0";
  if (m->actuator_ctrllimited[a] && (m->actuator_ctrlrange[2 * a] > 0 || m->actuator_ctrlrange[2 * a + 1] < 0))
    return "its ctrlrange does not contain 0";
  return "";
}

// B_j: the body-frame wrench about the vehicle origin of one unit of ctrl.
Eigen::Matrix<double, 6, 1> unitWrench(const mjModel* m, int a, int site) {
  const mjtNum* g = m->actuator_gear + 6 * a;
  const mjtNum* sp = m->site_pos + 3 * site;
  const mjtNum* sq = m->site_quat + 4 * site;
  const Eigen::Matrix3d R = Eigen::Quaterniond(sq[0], sq[1], sq[2], sq[3]).normalized().toRotationMatrix();
  const Eigen::Vector3d f = R * Eigen::Vector3d(g[0], g[1], g[2]);
  const Eigen::Vector3d t = Eigen::Vector3d(sp[0], sp[1], sp[2]).cross(f) + R * Eigen::Vector3d(g[3], g[4], g[5]);
  Eigen::Matrix<double, 6, 1> w;
  w << f, t;
  return m->actuator_gainprm[a * mjNGAIN] * w;
}

}  // namespace

std::string ThrusterLayout::actuatedText() const {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    if (actuated[static_cast<size_t>(i)]) s += (s.empty() ? "" : ", ") + std::string(kWrenchDofNames[i]);
  }
  return s.empty() ? "none" : s;
}

ThrusterLayout readThrusters(const mjModel* m, int body) {
  ThrusterLayout t;
  std::vector<Eigen::Matrix<double, 6, 1>> cols;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo, hi, gain;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_SITE) continue;
    const int site = m->actuator_trnid[2 * a];
    if (m->site_bodyid[site] != body) continue;
    const std::string why = notAThruster(m, a);
    if (!why.empty()) {
      throw KeyError("vehicle.body", "actuator '" + actuatorName(m, a) +
                                         "' drives a site of the vehicle but is not a thruster: " + why);
    }
    t.actuators.push_back(a);
    t.names.push_back(actuatorName(m, a));
    cols.push_back(unitWrench(m, a, site));
    const bool limited = m->actuator_ctrllimited[a];
    lo.push_back(limited ? m->actuator_ctrlrange[2 * a] : -inf);
    hi.push_back(limited ? m->actuator_ctrlrange[2 * a + 1] : inf);
    gain.push_back(m->actuator_gainprm[a * mjNGAIN]);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(cols.size());
  t.B.resize(6, n);
  for (Eigen::Index j = 0; j < n; ++j) t.B.col(j) = cols[static_cast<size_t>(j)];
  t.lo = Eigen::Map<const Eigen::VectorXd>(lo.data(), n);
  t.hi = Eigen::Map<const Eigen::VectorXd>(hi.data(), n);
  t.gain = Eigen::Map<const Eigen::VectorXd>(gain.data(), n);
  if (n == 0) return t;
  // e_i in range(B) <=> |U_r^T e_i| = 1, U_r the left singular vectors of the nonzero singular values
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(t.B, Eigen::ComputeFullU);
  const Eigen::VectorXd& sv = svd.singularValues();
  Eigen::Index rank = 0;
  while (rank < sv.size() && sv(rank) > 1e-9 * sv(0)) ++rank;
  const Eigen::MatrixXd Ur = svd.matrixU().leftCols(rank);
  for (int i = 0; i < 6; ++i) t.actuated[static_cast<size_t>(i)] = Ur.row(i).squaredNorm() > 1.0 - 1e-9;
  return t;
}

}  // namespace vmsim
