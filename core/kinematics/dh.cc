#include "core/kinematics/dh.h"

#include <cctype>

#include "core/expects.h"

namespace vmsim {

const char* const kMjcfNameRule = "a name is 1 to 100 letters, digits and _ - . : [ ]";

bool isMjcfName(const std::string& name) {
  if (name.empty() || name.size() > 100) return false;
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '.' && c != ':' && c != '[' && c != ']') return false;
  }
  return true;
}

const char* toString(DhConvention c) { return c == DhConvention::Standard ? "standard" : "modified"; }

Eigen::Isometry3d modifiedDhTransform(double a, double alpha, double d, double theta) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  T.translate(Eigen::Vector3d(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, d));
  return T;
}

Eigen::Isometry3d dhTransform(double d, double theta, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0.0, sa, ca, d, 0.0, 0.0, 0.0, 1.0;
  Eigen::Isometry3d T;
  T.matrix() = A;
  return T;
}

DhChain::DhChain(std::vector<DhRow> rows, const Eigen::Isometry3d& base, const Eigen::Isometry3d& tool,
                 DhConvention convention)
    : rows_(std::move(rows)), base_(base), tool_(tool), convention_(convention) {
  VMSIM_EXPECTS(!rows_.empty(), "a DH chain of at least one joint");
}

std::string DhChain::jointName(int i) const {
  const std::string& n = rows_.at(static_cast<size_t>(i)).name;
  return n.empty() ? "joint" + std::to_string(i + 1) : n;
}

std::vector<Eigen::Isometry3d> DhChain::frames(const Eigen::VectorXd& q) const {
  VMSIM_EXPECTS(q.size() == dof(), "one position per DH joint");
  std::vector<Eigen::Isometry3d> T;
  T.reserve(rows_.size() + 2);
  T.push_back(base_);
  for (size_t i = 0; i < rows_.size(); ++i) {
    const DhRow& r = rows_[i];
    const double qi = q[static_cast<Eigen::Index>(i)];
    const double d = r.type == JointType::Prismatic ? r.d + qi : r.d;
    const double theta = r.type == JointType::Revolute ? r.theta + qi : r.theta;
    T.push_back(T.back() * (convention_ == DhConvention::Standard ? dhTransform(d, theta, r.a, r.alpha)
                                                                  : modifiedDhTransform(r.a, r.alpha, d, theta)));
  }
  T.push_back(T.back() * tool_);
  return T;
}

Eigen::Isometry3d DhChain::forward(const Eigen::VectorXd& q) const { return frames(q).back(); }

}  // namespace vmsim
