// Renders a MuJoCo state to RGB pixels with decorations: end-effector trail, target marker,
// and a text overlay.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "render/camera.h"
#include "render/osmesa_context.h"

namespace vmsim::render {

struct SceneOptions {
  int width = 640;       // [px]
  int height = 480;      // [px]
  int msaa_samples = 4;  // offscreen multisamples (0 = off)
  bool shadows = true;
  bool reflections = true;
  CameraSpec camera;                                  // free / follow:<body> / model camera
  int trail_points = 300;                             // how many recent end-effector positions the trail keeps
  double trail_width = 3.0;                           // [px] line width of trail segments (lines, not capsules:
                                                      // 300 capsules in every pass halved the frame rate)
  double target_marker_radius = 0.03;                 // [m] sphere drawn at the caller's target
  float trail_rgba[4] = {0.1f, 0.8f, 1.0f, 1.0f};     // newest segment colour
  float target_rgba[4] = {1.0f, 0.1f, 0.05f, 0.45f};  // translucent red marker
  int extra_geoms = 64;                               // room for further decorations beyond the model + trail
  int fontscale = 0;                                  // mjFONTSCALE_*; 0 = chosen from the height
  // Background where nothing is drawn (depth = far plane), a vertical gradient from the top
  // of the frame to the bottom; used only when the model has no skybox texture.
  bool sky = true;
  float sky_top_rgb[3] = {0.42f, 0.62f, 0.85f};
  float sky_bottom_rgb[3] = {0.85f, 0.90f, 0.95f};
  double axes_length = 0.12;          // [m] of the orientation axes drawn by setFrameAxes() (a render
                                      // run: 12% of the camera distance)
  int overlay_grid = mjGRID_TOPLEFT;  // mjGRID_*: the corner the overlay text is drawn in
  // A floor drawn into the picture only (the model is not changed: nothing collides with it):
  // a light plane at height floor_z [m] with grid lines every floor_spacing [m], floor_half [m]
  // from floor_center in x and y. For models without a floor of their own (URDF arms).
  bool floor = false;
  double floor_z = 0.0;
  double floor_center[2] = {0.0, 0.0};
  double floor_half = 2.0;
  double floor_spacing = 0.25;
  float floor_rgba[4] = {0.80f, 0.80f, 0.78f, 1.0f};
  float floor_line_rgba[4] = {0.55f, 0.56f, 0.58f, 1.0f};
};

// The most grid lines of the floor across each axis.
constexpr int kMaxFloorLines = 41;

// Owns its own OsmesaContext and mjvScene, allocated once in the constructor; render()
// allocates nothing. One thread at a time.
class SceneRenderer {
 public:
  // Throws std::runtime_error on a bad size or an unknown camera/body name.
  SceneRenderer(const mjModel* m, const SceneOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Appends an end-effector position (world frame, [m]) to the trail; oldest dropped.
  void pushTrailPoint(const Eigen::Vector3d& p_world);
  void clearTrail();
  // Marker position (world frame, [m]); drawn until clearTarget().
  void setTarget(const Eigen::Vector3d& p_world);
  void clearTarget();
  // Orientation axes (x red, y green, z blue lines of options.axes_length) of the target
  // (translucent, 4 px) and of the end effector (opaque, 6 px), world frame; drawn until clearFrameAxes().
  void setFrameAxes(const Eigen::Vector3d& target_p, const Eigen::Matrix3d& target_R, const Eigen::Vector3d& ee_p,
                    const Eigen::Matrix3d& ee_R);
  void clearFrameAxes();
  // Whether the background is filled with the sky gradient (the model has no skybox).
  bool fillsSky() const { return fill_sky_; }
  // Text overlay in the options' overlay_grid corner: one (label, value) pair per line, e.g.
  // {"t", "1.25 s"}; no lines: no overlay.
  void setOverlay(const std::vector<std::pair<std::string, std::string>>& lines);

  // Renders the state in `d` (positions must be current: call mj_forward/mj_step first)
  // and returns the frame: width*height*3 bytes, RGB, rows top-down. Valid until the next
  // render(). `d` is only read.
  const std::uint8_t* render(mjData* d);

  // Follow camera: jump to the tracked body now instead of gliding there (done on the
  // first render automatically; call again after teleporting the body).
  void snapCamera(const mjData* d);

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }
  const std::vector<std::uint8_t>& frame() const { return frame_; }
  // The abstract camera (e.g. to adjust distance/azimuth) and the GL camera of the last frame.
  mjvCamera& camera() { return camera_; }
  const mjvGLCamera& lastGlCamera() const { return scene_.camera[0]; }
  mjvOption& visualOptions() { return options_vis_; }
  mjvScene& scene() { return scene_; }
  OsmesaContext& context() { return context_; }

 private:
  void addTrailGeoms();
  void addTargetGeom();
  void addAxesGeoms();
  void addFloorGeoms();
  void fillSky();
  mjvGeom* nextGeom();

  const mjModel* model_;
  SceneOptions options_;
  OsmesaContext context_;
  mjvCamera camera_;
  mjvOption options_vis_;
  mjvPerturb perturb_;
  mjvScene scene_;
  std::vector<Eigen::Vector3d> trail_;  // ring buffer of trail_points positions [m]
  std::size_t trail_start_ = 0;
  std::size_t trail_count_ = 0;
  bool camera_snapped_ = false;
  bool has_target_ = false;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  bool has_axes_ = false;
  Eigen::Vector3d axes_p_[2];
  Eigen::Matrix3d axes_R_[2];
  bool fill_sky_ = false;
  std::vector<std::uint8_t> sky_rgb_;  // bottom-up frame for the background fill
  std::vector<float> sky_depth_;
  std::string overlay_labels_;
  std::string overlay_values_;
  std::vector<std::uint8_t> frame_;
};

// Standard overlay lines for a control run: time [s], position error [m], gains, method.
std::vector<std::pair<std::string, std::string>> runOverlay(double t, double pos_err, const std::string& gains,
                                                            const std::string& method);

}  // namespace vmsim::render
