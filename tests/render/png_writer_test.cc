#include "render/png_writer.h"

#include <gtest/gtest.h>

#include "render/scene_renderer.h"
#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

using testing::fileExists;
using testing::makeTempDir;
using testing::readPngRgb;

TEST(WritePng, RoundTripsPixelsExactlyTopDown) {
  const std::string dir = makeTempDir();
  const int w = 7, h = 5;
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 37);
  rgb[0] = 255;  // top-left pixel red
  rgb[1] = 0;
  rgb[2] = 0;
  writePng(dir + "/x.png", rgb.data(), w, h);
  const testing::RgbImage img = readPngRgb(dir + "/x.png");
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.rgb, rgb);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WritePng, MissingDirectoryThrowsNamingThePath) {
  std::vector<std::uint8_t> rgb(4 * 4 * 3, 0);
  try {
    writePng("/nonexistent_dir_vmsim/x.png", rgb.data(), 4, 4);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_vmsim/x.png"), std::string::npos) << e.what();
  }
}

TEST(PngSequenceSink, WritesNumberedDecodableFramesOfTheRenderedSize) {
  mjModel* m = testing::loadXmlString(testing::kSceneXml);
  mjData* d = mj_makeData(m);
  const std::string dir = makeTempDir();
  SceneOptions o;
  o.width = 160;
  o.height = 120;
  o.msaa_samples = 0;
  SceneRenderer r(m, o);
  PngSequenceSink sink(dir, 160, 120);
  for (int k = 0; k < 3; ++k) {
    d->qpos[0] = 0.7 * k;
    mj_forward(m, d);
    sink.write(r.render(d));
  }
  sink.close();
  EXPECT_EQ(sink.framesWritten(), 3);
  EXPECT_EQ(sink.framePath(2), dir + "/frame_000002.png");
  std::vector<testing::RgbImage> frames;
  for (int k = 0; k < 3; ++k) frames.push_back(readPngRgb(sink.framePath(k)));
  EXPECT_FALSE(fileExists(sink.framePath(3)));
  for (const auto& f : frames) {
    EXPECT_EQ(f.width, 160);
    EXPECT_EQ(f.height, 120);
  }
  EXPECT_EQ(frames[2].rgb, r.frame()) << "the last file holds the last rendered frame";
  EXPECT_NE(frames[0].rgb, frames[1].rgb) << "frames change as the arm moves";
  const std::string count = testing::runCommand("ls -A '" + dir + "' | wc -l");
  EXPECT_EQ(count, "3") << "temporary files left behind";
  std::system(("rm -rf '" + dir + "'").c_str());
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(PngSequenceSink, MissingDirectoryThrows) {
  EXPECT_THROW(PngSequenceSink("/nonexistent_dir_vmsim", 16, 16), std::runtime_error);
}

}  // namespace
}  // namespace vmsim::render
