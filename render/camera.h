// Camera choice for rendering: free (whole-scene default view), follow a body, or a model camera.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace vmsim::render {

enum class CameraMode {
  kFree,    // fixed view of the whole scene: lookat = model centre, distance ~ model extent
  kFollow,  // mjCAMERA_TRACKING: keeps `name` (a body, e.g. the vehicle) in view as it moves
  kNamed,   // mjCAMERA_FIXED: the model camera called `name`
};

struct CameraSpec {
  CameraMode mode = CameraMode::kFree;
  std::string name;          // body (kFollow) or camera (kNamed); unused for kFree
  double distance = 0.0;     // [m] from lookat; <= 0: automatic (from the model extent)
  double azimuth = 1e300;    // [deg] about world z; >= 1e299: automatic (model default)
  double elevation = 1e300;  // [deg], negative looks down; >= 1e299: automatic
};

// Parses "free", "follow:<body>" or "<camera name>" (any other text names a model camera).
CameraSpec parseCameraSpec(const std::string& text);

// The mjvCamera for `spec`. Throws std::runtime_error listing the model's cameras (or
// bodies) when the name is not found.
mjvCamera makeCamera(const mjModel* m, const CameraSpec& spec);

}  // namespace vmsim::render
