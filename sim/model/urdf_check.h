// vmsim's own checks of a URDF model before MuJoCo's URDF reader sees it: that reader crashes
// on an unknown joint type, leaves an inverted limit unlimited, accepts inf and 1e308 in an
// origin (the run then fails), and names neither the file nor the line of most problems.
// Every refusal is a ConfigError "<file>:<line>: <element name='...'>: attribute 'A' = 'V':
// <problem>; allowed: <what>" (exit 2). The rules (docs/models.md, section 4):
//   - <link> and <joint> names: given, not empty, unique among the links / the joints;
//   - joint types: revolute, continuous, prismatic, fixed, planar, and floating from the link
//     named "world" only (MuJoCo frees top-level bodies only); names are case-sensitive;
//   - <parent link> and <child link>: links of the file, not the same link; every link but one
//     (the root) is the child of exactly one joint, and every link hangs from the root; at
//     most kMaxUrdfLinks links, no link more than kMaxUrdfDepth joints below the root;
//   - numbers: finite, |x| <= kMaxUrdfMagnitude (m, rad, kg, kg m^2), the count each
//     attribute takes (origin xyz / rpy, axis xyz, box size, mesh scale: 3);
//   - axes: not zero (norm >= 1e-9) on revolute, continuous, prismatic and planar joints;
//   - limits: revolute and prismatic joints need <limit lower upper> with lower <= upper;
//     effort and velocity >= 0;
//   - masses >= 0, inertia diagonals >= 0; a link moved by a joint needs a mass > 0 (its own or
//     that of the links fixed to it); box sizes, radii and lengths > 0.
#pragma once

#include "sim/model/xml_document.h"

namespace vmsim {

constexpr double kMaxUrdfMagnitude = 1e6;  // [m | rad | kg | kg m^2] the largest number vmsim reads
constexpr int kMaxUrdfLinks = 1000;
constexpr int kMaxUrdfDepth = 200;  // joints from the root to the deepest link

// Throws ConfigError at the first problem (in file order).
void checkUrdf(const XmlFile& urdf);

}  // namespace vmsim
