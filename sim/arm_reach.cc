#include "sim/arm_reach.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vmsim {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

double norm3(const mjtNum* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// How far body b's origin can be from its parent's point body_pos[b] in any configuration: each
// hinge of b turns b about its anchor (<= 2 |jnt_pos|), each slide travels its range; +inf for
// other joints and slides without a range.
double ownJointsTravel(const mjModel* m, int b) {
  double travel = 0;
  for (int k = 0; k < m->body_jntnum[b]; ++k) {
    const int j = m->body_jntadr[b] + k;
    if (m->jnt_type[j] == mjJNT_HINGE) {
      travel += 2 * norm3(m->jnt_pos + 3 * j);
    } else if (m->jnt_type[j] == mjJNT_SLIDE && m->jnt_limited[j]) {
      travel += std::max(std::abs(m->jnt_range[2 * j]), std::abs(m->jnt_range[2 * j + 1]));
    } else {
      return kUnbounded;
    }
  }
  return travel;
}

// An upper bound on |p - anchor| for every point p of body b's geoms, b in the subtree of joint
// j's body: the offsets along the path from b up to j's body.
double farthestGeomPoint(const mjModel* m, int j, int b) {
  double geoms = 0;
  for (int k = 0; k < m->body_geomnum[b]; ++k) {
    const int g = m->body_geomadr[b] + k;
    geoms = std::max(geoms, norm3(m->geom_pos + 3 * g) + m->geom_rbound[g]);
  }
  double path = norm3(m->jnt_pos + 3 * j) + geoms;
  for (int k = b; k != m->jnt_bodyid[j]; k = m->body_parentid[k])
    path += norm3(m->body_pos + 3 * k) + ownJointsTravel(m, k);
  return path;
}

bool inSubtreeOf(const mjModel* m, int b, int root) {
  for (; b > 0; b = m->body_parentid[b])
    if (b == root) return true;
  return false;
}

}  // namespace

std::vector<double> armJointReach(const mjModel* m, const std::vector<int>& arm_joints) {
  std::vector<double> reach;
  for (int j : arm_joints) {
    if (m->jnt_type[j] == mjJNT_SLIDE) {
      reach.push_back(1.0);
      continue;
    }
    if (m->jnt_type[j] != mjJNT_HINGE) return {};
    double r = 0;
    for (int b = 1; b < m->nbody; ++b) {
      if (m->body_geomnum[b] > 0 && inSubtreeOf(m, b, m->jnt_bodyid[j])) r = std::max(r, farthestGeomPoint(m, j, b));
    }
    if (!std::isfinite(r)) return {};
    reach.push_back(r);
  }
  return reach;
}

}  // namespace vmsim
