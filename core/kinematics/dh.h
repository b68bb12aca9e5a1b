// Denavit-Hartenberg kinematics, two conventions. Lengths in m, angles in rad; frame 0 is
// the arm's base frame.
//   standard (the seeds'):  A_i = Trans_z(d_i) Rot_z(theta_i) Trans_x(a_i) Rot_x(alpha_i);
//                           joint i moves about/along z of frame i-1.
//   modified (Craig's, as Franka publishes the Panda's table):
//                           A_i = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i);
//                           joint i moves about/along z of frame i. Row i holds a_{i-1} and
//                           alpha_{i-1} (the link before joint i) as `a` and `alpha`.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace vmsim {

enum class JointType { Revolute, Prismatic };
enum class DhConvention { Standard, Modified };
const char* toString(DhConvention c);

// One row of a DH table. For a revolute joint `theta` is the offset added to q_i;
// for a prismatic joint `d` is the offset added to q_i.
struct DhRow {
  JointType type = JointType::Revolute;
  double d = 0.0;
  double a = 0.0;
  double alpha = 0.0;
  double theta = 0.0;
  std::string name;  // joint name (isMjcfName); empty -> "joint<i>" (1-based)
  // Optional position range of q_i (rad | m); -inf/+inf = unlimited (DH `range: [lo, hi]`).
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool limited() const { return std::isfinite(lo) && std::isfinite(hi); }
};

// The longest DH table vmsim turns into MJCF: the chain nests one <body> per row inside
// <mujoco><worldbody>, and MuJoCo's XML parser (tinyxml2) refuses elements nested 100 deep
// (XML_ELEMENT_DEPTH_EXCEEDED), which a 97-row chain's innermost joint reaches. MJCF has no
// flat form of a kinematic chain, so longer tables are refused.
constexpr int kMaxDhRows = 96;

// A name vmsim writes into a generated MJCF (a DH joint name, `vmsim mjcf --name`): 1 to 100
// letters, digits and _ - . : [ ] (no quotes, '<', '&' or spaces: never XML markup).
// kMjcfNameRule says so in messages.
bool isMjcfName(const std::string& name);
extern const char* const kMjcfNameRule;

// The 4x4 homogeneous transform of one DH row (standard convention).
Eigen::Isometry3d dhTransform(double d, double theta, double a, double alpha);
// Modified convention: Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d).
Eigen::Isometry3d modifiedDhTransform(double a, double alpha, double d, double theta);

// A serial chain described by a DH table, with optional base and tool transforms:
//   0T_E = base * A_1(q_1) ... A_n(q_n) * tool.
class DhChain {
 public:
  explicit DhChain(std::vector<DhRow> rows, const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                   const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
                   DhConvention convention = DhConvention::Standard);

  int dof() const { return static_cast<int>(rows_.size()); }
  const std::vector<DhRow>& rows() const { return rows_; }
  const Eigen::Isometry3d& base() const { return base_; }
  const Eigen::Isometry3d& tool() const { return tool_; }
  DhConvention convention() const { return convention_; }
  // The index into frames() of the frame whose z axis joint i (0-based) moves about/along:
  // i (standard) or i + 1 (modified).
  int jointFrameIndex(int i) const { return convention_ == DhConvention::Standard ? i : i + 1; }
  std::string jointName(int i) const;  // 0-based index

  // Every frame 0T_i for i = 0..n (size n+1; frames[0] = base), then frames[n+1] = 0T_E
  // (the tool frame). q has size n.
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const;

  // The end-effector (tool) frame 0T_E.
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;

 private:
  std::vector<DhRow> rows_;
  Eigen::Isometry3d base_;
  Eigen::Isometry3d tool_;
  DhConvention convention_;
};

}  // namespace vmsim
