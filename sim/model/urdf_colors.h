// URDF <material> colours carried to the compiled model. MuJoCo 2.2.2's URDF reader colours
// a link's geoms with the material of the last <visual> it has read: a <collision> written
// before the link's <visual> stays grey, and with several coloured visuals every collision
// geom takes the last one's colour. vmsim sets geom_rgba itself after compiling:
//   - colours: robot-level <material name><color rgba/></material>, a <visual>'s inline
//     <material><color rgba/></material> (its name then also names that colour for later
//     visuals) or <material name/> naming one of those;
//   - a <visual> geom (kept with <mujoco><compiler discardvisual="false"/>) gets its own
//     colour; a <collision> geom the colour of the link's visual with the same index when the
//     link has as many visuals as collisions, else that of its first coloured visual;
//     without a colour, MuJoCo's default grey (0.5 0.5 0.5 1);
//   - a link's geoms are matched to its <visual>/<collision> elements in file order (MuJoCo's
//     order); a link whose compiled body has another number of geoms is left as MuJoCo made it.
// Colours change nothing in the physics (geom_rgba is read by the renderer only).
#pragma once

#include <mujoco/mujoco.h>

#include "sim/model/xml_document.h"

namespace vmsim {

// Sets the geom_rgba of `m`, compiled from `urdf`, as described above.
void applyUrdfColors(const XmlFile& urdf, mjModel* m);

}  // namespace vmsim
