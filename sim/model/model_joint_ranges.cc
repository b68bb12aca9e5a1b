#include "sim/model/model_joint_ranges.h"

namespace vmsim {

JointRanges modelJointRanges(const mjModel* m, const std::vector<int>& ids) {
  JointRanges r = JointRanges::unlimited(static_cast<int>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i) {
    const int j = ids[i];
    if (!m->jnt_limited[j]) continue;
    r.lo[static_cast<Eigen::Index>(i)] = m->jnt_range[2 * j];
    r.hi[static_cast<Eigen::Index>(i)] = m->jnt_range[2 * j + 1];
  }
  return r;
}

std::vector<bool> modelJointIsHinge(const mjModel* m, const std::vector<int>& ids) {
  std::vector<bool> out;
  for (int j : ids) out.push_back(m->jnt_type[j] == mjJNT_HINGE);
  return out;
}

}  // namespace vmsim
