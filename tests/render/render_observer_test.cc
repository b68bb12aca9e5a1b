// RenderObserver: the frame rule (count, times, sample-and-hold), the target drawn where an
// independent projection puts it, the follow-camera body choice and the overlay text.
#include "render/render_observer.h"

#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config.h"
#include "core/control/target.h"
#include "sim/experiment.h"
#include "sim/plant.h"
#include "tests/render/capture_sink.h"
#include "tests/render/render_test_support.h"
#include "tests/repo_path.h"

namespace vmsim::render {
namespace {

using vmsim::testing::repoPath;

using testing::CaptureSink;

// Records the model's field of view at the start of the run.
class FovyProbe : public RunObserver {
 public:
  void onStart(const Plant& plant, const Config&) override { fovy = plant.model()->vis.global.fovy; }
  double fovy = 0;
};

TEST(RenderFrameCount, IsEveryFrameTimeBeforeTheDuration) {
  EXPECT_EQ(renderFrameCount(1.0, 10.0), 10);
  EXPECT_EQ(renderFrameCount(10.0, 30.0), 300);
  EXPECT_EQ(renderFrameCount(0.1, 30.0), 3);     // 3 * (1/30) = 0.1 is not < 0.1
  EXPECT_EQ(renderFrameCount(1.05, 10.0), 11);   // t = 1.0 < 1.05 is a frame
  EXPECT_EQ(renderFrameCount(0.01, 10.0), 1);    // frame 0 always
  EXPECT_EQ(renderFrameCount(6.0, 29.97), 180);  // ceil(179.82)
  EXPECT_DOUBLE_EQ(frameTime(3, 30.0), 0.1);
  EXPECT_THROW(renderFrameCount(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(renderFrameCount(0.0, 10.0), std::invalid_argument);
}

struct RenderedRun {
  std::unique_ptr<CaptureSink> sink;
  std::unique_ptr<RenderObserver> observer;
  RunResult result;
  double fovy = 0;
};

RenderedRun renderRun(const std::string& config_rel, const std::vector<std::string>& sets, RenderSettings rs) {
  const Config config = loadConfigFile(repoPath(config_rel), sets);
  RenderedRun r;
  r.sink = std::make_unique<CaptureSink>(rs.width, rs.height);
  r.observer = std::make_unique<RenderObserver>(r.sink.get(), rs);
  FovyProbe probe;
  RunOptions options;
  options.observers = {r.observer.get(), &probe};
  r.result = runExperiment(config, options);
  r.fovy = probe.fovy;
  return r;
}

TEST(RenderObserver, WritesTheRuleFrameCountAndDrawsTheTargetAtItsProjection) {
  RenderSettings rs;
  rs.width = 320;
  rs.height = 240;
  rs.fps = 10;
  const std::vector<std::string> sets = {"sim.duration=0.5"};
  RenderedRun r = renderRun("configs/default.yaml", sets, rs);
  ASSERT_EQ(r.result.status, RunStatus::Ok);
  EXPECT_EQ(r.observer->framesWritten(), 5);
  ASSERT_EQ(r.sink->frames.size(), 5u);

  // Independent pinhole projection of the target at t = 0 from the free camera's spherical
  // parameters (not MuJoCo's GL camera).
  const Config config = loadConfigFile(repoPath("configs/default.yaml"), sets);
  const Eigen::Vector3d p = Target(config.target).at(0.0).p;
  const mjvCamera& cam = r.observer->renderer()->camera();
  ASSERT_EQ(cam.type, mjCAMERA_FREE);
  ASSERT_GT(r.fovy, 0.0);
  const Eigen::Vector2d px = testing::projectFreeCamera(p, cam, r.fovy, rs.width, rs.height);
  ASSERT_GT(px.x(), 10);
  ASSERT_LT(px.x(), rs.width - 10);
  ASSERT_GT(px.y(), 10);
  ASSERT_LT(px.y(), rs.height - 10);
  testing::RgbImage img{rs.width, rs.height, r.sink->frames[0]};
  const int cx = static_cast<int>(std::lround(px.x()));
  const int cy = static_cast<int>(std::lround(px.y()));
  EXPECT_TRUE(testing::redDominant(img.at(cx, cy))) << "pixel (" << cx << ", " << cy << ") = " << int(img.at(cx, cy)[0])
                                                    << " " << int(img.at(cx, cy)[1]) << " " << int(img.at(cx, cy)[2]);
  // The red blob around it is centred on the projection.
  double sx = 0, sy = 0, n = 0;
  for (int y = cy - 15; y <= cy + 15; ++y) {
    for (int x = cx - 15; x <= cx + 15; ++x) {
      if (testing::redDominant(img.at(x, y))) {
        sx += x;
        sy += y;
        n += 1;
      }
    }
  }
  ASSERT_GT(n, 4);
  EXPECT_NEAR(sx / n, px.x(), 2.5);
  EXPECT_NEAR(sy / n, px.y(), 2.5);
}

TEST(RenderObserver, HoldsTheLatestTickWhenControlIsCoarserThanFrames) {
  RenderSettings rs;
  rs.width = 96;
  rs.height = 64;
  rs.fps = 30;
  rs.msaa_samples = 0;
  // Control period 50 x 2 ms = 0.1 s: ticks at 0, 0.1, 0.2 ...; frames every 1/30 s.
  RenderedRun r = renderRun("configs/default.yaml", {"sim.duration=0.5", "sim.control_every=50"}, rs);
  ASSERT_EQ(r.result.status, RunStatus::Ok);
  ASSERT_EQ(r.sink->frames.size(), 15u);
  const auto& f = r.sink->frames;
  EXPECT_EQ(f[0], f[1]);  // t = 0, 1/30, 2/30 all show the tick at 0
  EXPECT_EQ(f[1], f[2]);
  EXPECT_NE(f[2], f[3]);  // t = 3/30 = 0.1 shows the tick at 0.1
  EXPECT_EQ(f[3], f[4]);
  EXPECT_EQ(f[4], f[5]);
  EXPECT_NE(f[5], f[6]);
}

TEST(RenderObserver, FollowPicksTheVehicleElseTheArmBase) {
  const Config uvms = loadConfigFile(repoPath("configs/uvms_kinematic.yaml"));
  const Plant uvms_plant(uvms);
  EXPECT_EQ(defaultFollowBody(uvms_plant.model(), uvms, uvms_plant), uvms.vehicle.body);
  const CameraSpec spec = resolveCamera("follow", uvms_plant, uvms);
  EXPECT_EQ(spec.mode, CameraMode::kFollow);
  EXPECT_EQ(spec.name, uvms.vehicle.body);

  const Config arm = loadConfigFile(repoPath("configs/default.yaml"));
  const Plant arm_plant(arm);
  EXPECT_EQ(defaultFollowBody(arm_plant.model(), arm, arm_plant), "link1");
  EXPECT_EQ(resolveCamera("overview", arm_plant, arm).mode, CameraMode::kNamed);
  try {
    resolveCamera("nosuch", arm_plant, arm);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overview"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("follow:<body>"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolveCamera("follow:nobody", arm_plant, arm), std::invalid_argument);
}

TEST(RenderObserver, OverlayShowsTimeErrorGainsMethodAndFeedforward) {
  const Config c = loadConfigFile(repoPath("configs/default.yaml"));
  const auto lines = experimentOverlay(c, 1.25, 0.0123, 0.5);
  std::string all;
  for (const auto& [k, v] : lines) all += k + "=" + v + ";";
  EXPECT_NE(all.find("time=1.250 s"), std::string::npos) << all;
  EXPECT_NE(all.find("pos error=0.0123 m"), std::string::npos) << all;
  EXPECT_NE(all.find("ori error=0.5000 rad"), std::string::npos) << all;
  EXPECT_NE(all.find("gains=K = 4 1/s"), std::string::npos) << all;
  EXPECT_NE(all.find("method=dls (lambda 0.02)"), std::string::npos) << all;
  EXPECT_NE(all.find("feedforward=on"), std::string::npos) << all;
}

TEST(RenderObserver, RejectsASinkOfAnotherSize) {
  CaptureSink sink(64, 48);
  RenderSettings rs;
  rs.width = 640;
  rs.height = 480;
  EXPECT_THROW(RenderObserver(&sink, rs), std::invalid_argument);
}

}  // namespace
}  // namespace vmsim::render
