// Framing a run: the world-axis box that holds every geom of the robot (vehicle included) at
// every state of the run and the target's path, and the free camera that sees all of it.
//   - A geom's box is its world AABB: the local box of its shape (primitive sizes, a mesh's
//     vertices) turned by the geom's orientation. Planes and the world body's geoms (floor,
//     seabed, obstacles) are left out, as is the target's mocap body (the target's position is
//     added as a point with the marker's radius).
//   - fitCamera(): lookat = the box's centre; the distance at which all 8 corners of the box
//     project inside the frame, `margin` (a fraction of the half-width / half-height) from each
//     edge, for the model's vertical field of view (<visual><global fovy>) and the frame's
//     aspect ratio (width / height), seen from the given azimuth and elevation. The camera is
//     fixed (mjCAMERA_FREE): a moving vehicle's whole path is in the box, so it never leaves
//     the frame.
#pragma once

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/experiment.h"

namespace vmsim::render {

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  bool empty() const { return !(lo.x() <= hi.x()); }
  // Adds a ball of radius `r` (non-finite points are skipped: a diverged state).
  void add(const Eigen::Vector3d& p, double r = 0.0);
  void add(const Box& b);
  Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
};

// The world AABB of geom `g` in `d` (kinematics current).
Box geomBox(const mjModel* m, const mjData* d, int g);

// The union of the geoms' boxes of every body but the world and `skip_body` (-1: none), planes left out.
Box robotBox(const mjModel* m, const mjData* d, int skip_body);

// The target marker's radius in the box [m].
constexpr double kTargetMarkerRadius = 0.05;

// The target's path as the config gives it over sim.duration (201 samples), balls of `radius`.
Box targetPathBox(const Config& config, double radius = kTargetMarkerRadius);

// The free camera described above; margin in [0, 0.45].
mjvCamera fitCamera(const mjModel* m, const Box& box, double azimuth, double elevation, double aspect,
                    double margin = 0.1);

// The body holding the target's mocap geom, -1 when the plant has none.
int targetBody(const Plant& plant);

// A RunObserver that collects the run's box: at the start and at every tick, the robot's
// geoms at the tick's positions (qpos and mocap copied into a private mjData, kinematics run
// there: the plant is only read) and the target's position. Used by `vmsim render` in a run
// before the rendered one and by `vmsim replay` over the logged ticks.
class RunFraming : public RunObserver {
 public:
  explicit RunFraming(double target_radius = kTargetMarkerRadius) : target_radius_(target_radius) {}
  ~RunFraming() override;
  RunFraming(const RunFraming&) = delete;
  RunFraming& operator=(const RunFraming&) = delete;
  void onStart(const Plant& plant, const Config& config) override;
  void onTick(const Plant& plant, const TickRecord& tick) override;
  const Box& box() const { return box_; }

 private:
  void addState(const Plant& plant);
  double target_radius_;
  const mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int skip_body_ = -1;
  Box box_;
};

}  // namespace vmsim::render
