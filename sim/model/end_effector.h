// The end effector: a site (model.site), or a point fixed in a body (model.body with
// model.offset [m, body frame]) for models without sites, such as URDF (a tool link).
// Its frame: position = the site / the body point (world, m); orientation = the site's /
// the body's frame. Jacobians: 3 x nv each, row-major, world frame, w.r.t. qvel (MuJoCo's).
#pragma once

#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/kinematics/task_space.h"

namespace vmsim {

struct EndEffectorSpec {
  std::string site = "ee";
  bool site_given = false;                           // the config names a site explicitly
  std::string body;                                  // non-empty: a body end effector
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // [m] in the body frame
};

class EndEffector {
 public:
  // Resolves the spec on the model. Throws KeyError (model.site, model.body or model.offset)
  // listing the candidates (sites, bodies) and what to set.
  EndEffector(const mjModel* m, const EndEffectorSpec& spec);

  int bodyId() const { return body_; }
  int siteId() const { return site_; }                   // -1 for a body end effector
  std::string describe() const { return description_; }  // "site 'ee'" / "body 'tool0' + [0 0 0.1] m"

  Frame frame(const mjData* d) const;
  // jacp, jacr: 3 x nv row-major buffers.
  void jacobian(const mjModel* m, mjData* d, mjtNum* jacp, mjtNum* jacr) const;

 private:
  int site_ = -1;
  int body_ = -1;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  std::string description_;
};

}  // namespace vmsim
