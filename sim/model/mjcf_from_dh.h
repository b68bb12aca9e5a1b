// Builds an MJCF model from a DH table (core/kinematics/dh.h). Standard DH: body i carries joint i
// (hinge or slide along its local z) and sits in DH frame i-1; the next body is placed at
// Trans_z(d) Rot_z(theta) Trans_x(a) Rot_x(alpha) (q = 0). Modified DH: body i sits in DH
// frame i, placed at Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i) (q = 0)
// in body i-1, and carries joint i along its z. A row's `range` makes its joint limited
// (limited="true" range="lo hi", MuJoCo 2.2.2 has autolimits off). The end-effector site "ee" sits at frame n. The
// scene has a floor (just below frame 0), a pedestal, a light, a camera and a mocap body "target". Geoms do not collide
// (a kinematic study, not a contact one). Names (the model's, the joints') are XML-escaped, so whatever they hold stays
// a name.
#pragma once

#include <string>
#include <vector>

#include "core/kinematics/dh.h"

namespace vmsim {

struct DhMjcfOptions {
  std::string model_name = "dh_arm";
  double link_radius = 0.03;  // [m] capsule radius of each link
  double density = 1000;      // [kg/m^3]
  double base_height = 0.0;   // [m] world z of frame 0
  DhConvention convention = DhConvention::Standard;
};

std::string mjcfFromDh(const std::vector<DhRow>& rows, const DhMjcfOptions& options = {});

}  // namespace vmsim
