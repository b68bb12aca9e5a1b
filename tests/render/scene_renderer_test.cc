#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

using testing::kSceneNoTargetXml;
using testing::kSceneXml;
using testing::loadXmlString;
using testing::redDominant;

constexpr int kW = 160;
constexpr int kH = 120;

class SceneRendererTest : public ::testing::Test {
 protected:
  void SetUp() override { load(kSceneXml); }
  void TearDown() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  void load(const char* xml) {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
    m_ = loadXmlString(xml);
    d_ = mj_makeData(m_);
    mj_forward(m_, d_);
  }
  SceneOptions options(const std::string& camera = "free") const {
    SceneOptions o;
    o.width = kW;
    o.height = kH;
    o.msaa_samples = 0;
    o.camera = parseCameraSpec(camera);
    return o;
  }
  void moveTarget(const Eigen::Vector3d& p) {
    for (int i = 0; i < 3; ++i) d_->mocap_pos[i] = p[i];
    mj_forward(m_, d_);
  }
  static const std::uint8_t* pixel(const std::uint8_t* rgb, const Eigen::Vector2d& px) {
    const int x = static_cast<int>(px.x());
    const int y = static_cast<int>(px.y());
    return rgb + (y * kW + x) * 3;
  }
  static bool inside(const Eigen::Vector2d& px) {
    return px.x() >= 2 && px.x() < kW - 2 && px.y() >= 2 && px.y() < kH - 2;
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

TEST_F(SceneRendererTest, FreeCameraDrawsTargetAtIndependentlyProjectedPixel) {
  SceneRenderer r(m_, options());
  const mjvCamera cam = r.camera();
  // Two positions: one projecting into the upper half of the image, one into the lower.
  const Eigen::Vector3d upper(-0.3, 0.6, 0.6);
  const Eigen::Vector3d lower(0.5, -0.6, 0.3);
  const Eigen::Vector2d pu = testing::projectFreeCamera(upper, cam, m_->vis.global.fovy, kW, kH);
  const Eigen::Vector2d pl = testing::projectFreeCamera(lower, cam, m_->vis.global.fovy, kW, kH);
  ASSERT_TRUE(inside(pu) && inside(pl)) << pu.transpose() << " / " << pl.transpose();
  ASSERT_LT(pu.y(), kH / 2.0);
  ASSERT_GT(pl.y(), kH / 2.0);

  moveTarget(upper);
  const std::vector<std::uint8_t> at_upper(r.render(d_), r.render(d_) + kW * kH * 3);
  moveTarget(lower);
  const std::uint8_t* at_lower = r.render(d_);

  const std::uint8_t* p = pixel(at_upper.data(), pu);
  EXPECT_TRUE(redDominant(p)) << "upper: " << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
  EXPECT_FALSE(redDominant(pixel(at_upper.data(), pl)));
  p = pixel(at_lower, pl);
  EXPECT_TRUE(redDominant(p)) << "lower: " << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
  EXPECT_FALSE(redDominant(pixel(at_lower, pu)));
}

TEST_F(SceneRendererTest, FixedModelCameraDrawsTargetWhereItsPoseProjectsIt) {
  SceneRenderer r(m_, options("side"));
  // Camera 'side': pos (0,-2,0.5), looks along +y, up +z, fovy from the model.
  const double fovy = m_->cam_fovy[mj_name2id(m_, mjOBJ_CAMERA, "side")];
  const Eigen::Vector3d target(0.45, 0.0, 0.75);  // right of and above the image centre
  moveTarget(target);
  const Eigen::Vector2d px = testing::projectPinhole(target, {0, -2, 0.5}, {0, 1, 0}, {0, 0, 1}, fovy, kW, kH);
  ASSERT_TRUE(inside(px));
  EXPECT_GT(px.x(), kW / 2.0);
  EXPECT_LT(px.y(), kH / 2.0);
  const std::uint8_t* rgb = r.render(d_);
  EXPECT_TRUE(redDominant(pixel(rgb, px)));
  // The mirror position (left, below centre) is not red.
  EXPECT_FALSE(redDominant(pixel(rgb, {kW - px.x(), kH - px.y()})));
}

TEST_F(SceneRendererTest, CallerTargetMarkerIsDrawnWhenModelHasNoTarget) {
  load(kSceneNoTargetXml);
  SceneOptions o = options();
  o.target_marker_radius = 0.08;
  SceneRenderer r(m_, o);
  const Eigen::Vector3d target(0.2, -0.4, 0.4);
  const Eigen::Vector2d px = testing::projectFreeCamera(target, r.camera(), m_->vis.global.fovy, kW, kH);
  ASSERT_TRUE(inside(px));
  EXPECT_FALSE(redDominant(pixel(r.render(d_), px)));
  r.setTarget(target);
  const std::uint8_t* p = pixel(r.render(d_), px);
  EXPECT_TRUE(redDominant(p)) << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
  r.clearTarget();
  EXPECT_FALSE(redDominant(pixel(r.render(d_), px)));
}

TEST_F(SceneRendererTest, FollowCameraKeepsMovingVehicleInTheCentre) {
  SceneRenderer follow(m_, options("follow:vehicle"));
  SceneRenderer fixed(m_, options("free"));
  const int qadr = m_->jnt_qposadr[m_->body_jntadr[mj_name2id(m_, mjOBJ_BODY, "vehicle")]];
  auto is_yellow = [](const std::uint8_t* p) { return p[0] > 90 && p[1] > 80 && p[2] < 50; };
  for (double x : {-1.0, 4.0, 8.0}) {
    d_->qpos[qadr + 0] = x;
    d_->qpos[qadr + 1] = 3.0;
    mj_forward(m_, d_);
    follow.snapCamera(d_);  // a 5 m jump: no gliding
    const std::uint8_t* centre = follow.render(d_) + (kH / 2 * kW + kW / 2) * 3;
    EXPECT_TRUE(is_yellow(centre)) << "x=" << x << ": " << int(centre[0]) << "," << int(centre[1]) << ","
                                   << int(centre[2]);
  }
  // Driving smoothly (2 cm per frame), the tracking camera follows without snapping.
  for (int k = 0; k <= 100; ++k) {
    d_->qpos[qadr + 0] = 8.0 + 0.02 * k;
    mj_forward(m_, d_);
    follow.render(d_);
  }
  const std::uint8_t* driving = follow.frame().data() + (kH / 2 * kW + kW / 2) * 3;
  EXPECT_TRUE(is_yellow(driving));
  // Far away, the vehicle has left the fixed free view's centre.
  const std::uint8_t* centre = fixed.render(d_) + (kH / 2 * kW + kW / 2) * 3;
  EXPECT_FALSE(is_yellow(centre));
}

TEST_F(SceneRendererTest, TrailIsDrawnAlongPushedEndEffectorPositions) {
  SceneOptions o = options();
  o.trail_width = 7;
  o.trail_points = 50;
  SceneRenderer r(m_, o);
  const Eigen::Vector3d a(0.3, -0.7, 0.35), b(0.9, -0.7, 0.35);
  const Eigen::Vector2d mid = testing::projectFreeCamera(0.5 * (a + b), r.camera(), m_->vis.global.fovy, kW, kH);
  ASSERT_TRUE(inside(mid));
  auto is_cyan = [](const std::uint8_t* p) { return p[1] > p[0] + 60 && p[2] > p[0] + 60; };
  EXPECT_FALSE(is_cyan(pixel(r.render(d_), mid)));
  for (int i = 0; i <= 40; ++i) r.pushTrailPoint(a + (b - a) * (i / 40.0));
  const std::uint8_t* p = pixel(r.render(d_), mid);
  EXPECT_TRUE(is_cyan(p)) << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
  r.clearTrail();
  EXPECT_FALSE(is_cyan(pixel(r.render(d_), mid)));
}

TEST_F(SceneRendererTest, TrailKeepsOnlyTheLastNPoints) {
  SceneOptions o = options();
  o.trail_points = 10;
  o.trail_width = 7;
  SceneRenderer r(m_, o);
  // 30 points along a line: only the newest 10 (last third) are drawn.
  const Eigen::Vector3d a(0.3, -0.7, 0.35), b(0.9, -0.7, 0.35);
  for (int i = 0; i < 30; ++i) r.pushTrailPoint(a + (b - a) * (i / 29.0));
  const mjvCamera cam = r.camera();
  const Eigen::Vector2d old_px = testing::projectFreeCamera(a + (b - a) * 0.2, cam, m_->vis.global.fovy, kW, kH);
  const Eigen::Vector2d new_px = testing::projectFreeCamera(a + (b - a) * 0.85, cam, m_->vis.global.fovy, kW, kH);
  const std::uint8_t* rgb = r.render(d_);
  auto is_cyan = [](const std::uint8_t* p) { return p[1] > p[0] + 60 && p[2] > p[0] + 60; };
  EXPECT_TRUE(is_cyan(pixel(rgb, new_px)));
  EXPECT_FALSE(is_cyan(pixel(rgb, old_px)));
}

TEST_F(SceneRendererTest, OverlayTextChangesTopLeftCornerOnly) {
  SceneOptions o = options();
  o.width = 320;
  o.height = 240;
  SceneRenderer r(m_, o);
  const std::vector<std::uint8_t> plain(r.render(d_), r.render(d_) + 320 * 240 * 3);
  r.setOverlay(runOverlay(1.25, 0.0123, "Kp=2.0", "dls"));
  const std::uint8_t* text = r.render(d_);
  long changed_top_left = 0, changed_bottom_right = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * 320 + x) * 3;
      const bool differs = plain[i] != text[i] || plain[i + 1] != text[i + 1];
      if (differs && x < 160 && y < 120) ++changed_top_left;
      if (differs && x >= 160 && y >= 120) ++changed_bottom_right;
    }
  }
  EXPECT_GT(changed_top_left, 200);
  EXPECT_EQ(changed_bottom_right, 0);
}

TEST_F(SceneRendererTest, FramesChangeWhenTheArmMoves) {
  SceneRenderer r(m_, options());
  const std::vector<std::uint8_t> before(r.render(d_), r.render(d_) + kW * kH * 3);
  d_->qpos[0] = 1.5;
  mj_forward(m_, d_);
  const std::uint8_t* after = r.render(d_);
  long differing = 0;
  for (std::size_t i = 0; i < before.size(); ++i) differing += before[i] != after[i];
  EXPECT_GT(differing, 100);
}

}  // namespace
}  // namespace vmsim::render
