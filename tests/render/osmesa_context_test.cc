#include "render/osmesa_context.h"

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

using testing::kSceneXml;
using testing::loadXmlString;

// Renders model camera `side` (looks horizontally along +y) into `ctx`, returns top-down RGB.
std::vector<std::uint8_t> renderSide(const mjModel* m, mjData* d, OsmesaContext& ctx) {
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjv_defaultScene(&scn);
  mjv_makeScene(m, &scn, 200);
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(m, mjOBJ_CAMERA, "side");
  ctx.makeCurrent();
  mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
  mjr_render(ctx.viewport(), &scn, ctx.mjr());
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(ctx.width() * ctx.height() * 3));
  ctx.readRgb(rgb.data());
  mjv_freeScene(&scn);
  return rgb;
}

TEST(OsmesaContext, OffscreenBufferHasRequestedSizeNotModelDefault) {
  mjModel* m = loadXmlString(kSceneXml);  // model asks for 320x240
  {
    OsmesaContext ctx(m, 160, 120, 2);
    EXPECT_EQ(ctx.mjr()->offWidth, 160);
    EXPECT_EQ(ctx.mjr()->offHeight, 120);
    EXPECT_EQ(ctx.mjr()->currentBuffer, mjFB_OFFSCREEN);
  }
  EXPECT_EQ(m->vis.global.offwidth, 320);  // the caller's model is untouched
  mj_deleteModel(m);
}

TEST(OsmesaContext, ReadRgbIsTopDownSkyAboveFloor) {
  mjModel* m = loadXmlString(kSceneXml);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  OsmesaContext ctx(m, 160, 120, 0);
  const std::vector<std::uint8_t> rgb = renderSide(m, d, ctx);
  const std::uint8_t* top = &rgb[(5 * 160 + 80) * 3];       // row 5 from the top
  const std::uint8_t* bottom = &rgb[(114 * 160 + 80) * 3];  // row 114
  // The sky is blue (b >> r,g); the floor is grey-blue with r,g close to b.
  EXPECT_GT(top[2], 2 * top[0]) << "top pixel should be sky blue";
  EXPECT_LT(bottom[2], 2 * bottom[0]) << "bottom pixel should be floor grey";
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(OsmesaContext, SeveralContextsRenderAlternatelyInOneProcess) {
  mjModel* m = loadXmlString(kSceneXml);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  OsmesaContext a(m, 160, 120, 0);
  OsmesaContext b(m, 96, 64, 4);
  const auto first_a = renderSide(m, d, a);
  const auto first_b = renderSide(m, d, b);
  const auto second_a = renderSide(m, d, a);
  EXPECT_EQ(first_b.size(), 96u * 64u * 3u);
  EXPECT_EQ(first_a, second_a) << "switching contexts must not disturb the other one";
  // Not blank: the frame has both sky and floor colours.
  long blue_sky = 0;
  for (std::size_t i = 0; i < first_b.size(); i += 3) {
    if (first_b[i + 2] > 2 * first_b[i]) ++blue_sky;
  }
  EXPECT_GT(blue_sky, 96 * 64 / 10);
  EXPECT_LT(blue_sky, 96 * 64 * 9 / 10);
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(OsmesaContext, SequentialContextsCanBeCreatedAndDestroyed) {
  mjModel* m = loadXmlString(kSceneXml);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  std::vector<std::uint8_t> reference;
  for (int i = 0; i < 3; ++i) {
    OsmesaContext ctx(m, 64, 48, 0);
    const auto rgb = renderSide(m, d, ctx);
    if (i == 0) reference = rgb;
    EXPECT_EQ(rgb, reference);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(OsmesaContext, BadSizeThrows) {
  mjModel* m = loadXmlString(kSceneXml);
  EXPECT_THROW(OsmesaContext(m, 0, 120), std::runtime_error);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace vmsim::render
