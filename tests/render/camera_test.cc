#include "render/camera.h"

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

TEST(CameraSpec, ParsesFreeFollowAndNamed) {
  EXPECT_EQ(parseCameraSpec("free").mode, CameraMode::kFree);
  const CameraSpec follow = parseCameraSpec("follow:vehicle");
  EXPECT_EQ(follow.mode, CameraMode::kFollow);
  EXPECT_EQ(follow.name, "vehicle");
  const CameraSpec named = parseCameraSpec("side");
  EXPECT_EQ(named.mode, CameraMode::kNamed);
  EXPECT_EQ(named.name, "side");
  EXPECT_THROW(parseCameraSpec("follow"), std::runtime_error);
  EXPECT_THROW(parseCameraSpec("follow:"), std::runtime_error);
}

TEST(MakeCamera, UnknownCameraListsModelCameras) {
  mjModel* m = testing::loadXmlString(testing::kSceneXml);
  try {
    makeCamera(m, parseCameraSpec("nope"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'nope'"), std::string::npos) << what;
    EXPECT_NE(what.find("side"), std::string::npos) << what;
    EXPECT_NE(what.find("top"), std::string::npos) << what;
  }
  mj_deleteModel(m);
}

TEST(MakeCamera, UnknownFollowBodyListsBodies) {
  mjModel* m = testing::loadXmlString(testing::kSceneXml);
  try {
    makeCamera(m, parseCameraSpec("follow:boat"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle"), std::string::npos) << e.what();
  }
  mj_deleteModel(m);
}

TEST(MakeCamera, ModesMapToMujocoCameraTypes) {
  mjModel* m = testing::loadXmlString(testing::kSceneXml);
  const mjvCamera free_cam = makeCamera(m, parseCameraSpec("free"));
  EXPECT_EQ(free_cam.type, mjCAMERA_FREE);
  EXPECT_GT(free_cam.distance, 0.0);
  const mjvCamera follow = makeCamera(m, parseCameraSpec("follow:vehicle"));
  EXPECT_EQ(follow.type, mjCAMERA_TRACKING);
  EXPECT_EQ(follow.trackbodyid, mj_name2id(m, mjOBJ_BODY, "vehicle"));
  const mjvCamera side = makeCamera(m, parseCameraSpec("side"));
  EXPECT_EQ(side.type, mjCAMERA_FIXED);
  EXPECT_EQ(side.fixedcamid, mj_name2id(m, mjOBJ_CAMERA, "side"));
  CameraSpec custom;
  custom.distance = 3.5;
  custom.azimuth = 10;
  custom.elevation = -30;
  const mjvCamera c = makeCamera(m, custom);
  EXPECT_DOUBLE_EQ(c.distance, 3.5);
  EXPECT_DOUBLE_EQ(c.azimuth, 10);
  EXPECT_DOUBLE_EQ(c.elevation, -30);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace vmsim::render
