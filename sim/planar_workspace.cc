#include "sim/planar_workspace.h"

#include <algorithm>
#include <cmath>

namespace vmsim {

std::optional<PlanarWorkspace> planarWorkspace(const Plant& plant) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  if (plant.vehicle() != nullptr || plant.armJointNames().empty()) return std::nullopt;
  std::vector<Eigen::Vector3d> anchors;
  for (const std::string& name : plant.armJointNames()) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || m->jnt_type[j] != mjJNT_HINGE) return std::nullopt;
    if (std::abs(d->xaxis[3 * j + 2]) < 1.0 - 1e-9) return std::nullopt;
    anchors.emplace_back(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
  }
  const int site = plant.siteId();
  anchors.emplace_back(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  double sum = 0, longest = 0;
  for (std::size_t i = 0; i + 1 < anchors.size(); ++i) {
    const double l = (anchors[i + 1] - anchors[i]).head<2>().norm();
    sum += l;
    longest = std::max(longest, l);
  }
  PlanarWorkspace ws;
  ws.center = anchors.front();
  ws.outer_radius = sum;
  ws.inner_radius = std::max(0.0, 2.0 * longest - sum);
  return ws;
}

}  // namespace vmsim
