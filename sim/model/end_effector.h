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

// The end effector when the config gives neither model.site nor model.body; `vmsim inspect
// MODEL` reports the same one. The rule:
//   1. the site "ee", if the model has one;
//   2. else the site on the end of the longest chain: of all sites, the one whose body has the
//      most hinge and slide joints on its path from the world (the first in model order on a
//      tie; a gripper's fingers carry no site, so their joints do not win);
//   3. else (a model without sites, e.g. a URDF) the body with the most hinge and slide joints
//      on its path from the world, the last in model order on a tie (a tool link fixed beyond
//      the last joint).
struct DefaultEndEffector {
  int site = -1;     // rules 1 and 2
  int body = -1;     // the site's body, or rule 3's; -1 when the model has no body but the world
  std::string rule;  // "" for rule 1, else why this one, for messages
};
DefaultEndEffector defaultEndEffector(const mjModel* m);

class EndEffector {
 public:
  // Resolves the spec on the model; without model.site and model.body, defaultEndEffector.
  // Throws KeyError (model.site, model.body or model.offset) listing the candidates (sites,
  // bodies, the nearest name) and what to set.
  EndEffector(const mjModel* m, const EndEffectorSpec& spec);

  int bodyId() const { return body_; }
  int siteId() const { return site_; }  // -1 for a body end effector
  // "site 'ee'" / "body 'tool0' + [0 0 0.1] m" / "site 'flange' (default: ...)"
  std::string describe() const { return description_; }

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
