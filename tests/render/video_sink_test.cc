#include "render/video_sink.h"

#include <fstream>

#include <dirent.h>
#include <gtest/gtest.h>

#include "render/scene_renderer.h"
#include "tests/render/render_test_support.h"
#include "tests/required_tools.h"

namespace vmsim::render {
namespace {

using testing::fileExists;
using testing::makeTempDir;
using testing::runCommand;

constexpr int kVideoW = 160;
constexpr int kVideoH = 120;
constexpr int kFrames = 24;

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = opendir(dir.c_str());
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") names.push_back(n);
  }
  closedir(d);
  return names;
}

// Decodes frame `index` of `video` to raw RGB (width*height*3 bytes) with the ffmpeg CLI.
std::vector<std::uint8_t> decodeFrame(const std::string& video, int index, const std::string& raw) {
  const std::string cmd = "ffmpeg -y -loglevel error -i '" + video + "' -vf 'select=eq(n\\," + std::to_string(index) +
                          ")' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" + raw + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(raw, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

double meanAbsDiff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

class VideoSinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = testing::loadXmlString(testing::kSceneXml);
    d_ = mj_makeData(m_);
    dir_ = makeTempDir();
  }
  void TearDown() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    std::system(("rm -rf '" + dir_ + "'").c_str());
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::string dir_;
};

TEST_F(VideoSinkTest, RendersMovingArmToBrowserPlayableH264WithExactFrameCount) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  SceneOptions o;
  o.width = kVideoW;
  o.height = kVideoH;
  o.camera = parseCameraSpec("side");
  SceneRenderer r(m_, o);
  const std::string path = dir_ + "/video.mp4";
  std::vector<std::uint8_t> first, last;
  {
    VideoSink sink(path, kVideoW, kVideoH, VideoOptions{});
    for (int k = 0; k < kFrames; ++k) {
      d_->qpos[0] = 0.1 * k;  // shoulder sweeps the arm round
      mj_forward(m_, d_);
      sink.write(r.render(d_));
      if (k == 0) first = r.frame();
      if (k == kFrames - 1) last = r.frame();
      EXPECT_FALSE(fileExists(path)) << "final name must appear only after close()";
    }
    sink.close();
    EXPECT_EQ(sink.framesWritten(), kFrames);
  }
  ASSERT_TRUE(fileExists(path));
  EXPECT_EQ(listDir(dir_).size(), 1u) << "temporary files left behind";
  const std::string probe = runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,pix_fmt,codec_name -of csv=p=0 '" +
      path + "'");
  EXPECT_EQ(probe, "h264,160,120,yuv420p," + std::to_string(kFrames));

  // Decoded frames match what was rendered (same orientation and colours, up to H.264
  // loss), are not blank, and differ from each other.
  const auto dec_first = decodeFrame(path, 0, dir_ + "/f0.rgb");
  const auto dec_last = decodeFrame(path, kFrames - 1, dir_ + "/fN.rgb");
  ASSERT_EQ(dec_first.size(), first.size());
  ASSERT_EQ(dec_last.size(), last.size());
  EXPECT_LT(meanAbsDiff(dec_first, first), 6.0);
  EXPECT_LT(meanAbsDiff(dec_last, last), 6.0);
  EXPECT_GT(meanAbsDiff(dec_first, dec_last), 0.3);
  int lo = 255, hi = 0;
  for (std::uint8_t v : dec_first) {
    lo = std::min<int>(lo, v);
    hi = std::max<int>(hi, v);
  }
  EXPECT_GT(hi - lo, 100) << "frame is blank";
  // Upside-down would put the blue sky at the bottom.
  const std::uint8_t* top = &dec_first[(3 * kVideoW + kVideoW / 2) * 3];
  const std::uint8_t* bottom = &dec_first[((kVideoH - 3) * kVideoW + kVideoW / 2) * 3];
  EXPECT_GT(top[2], 2 * top[0]);
  EXPECT_LT(bottom[2], 2 * bottom[0]);
}

// The whole-file check that close() applies: a whole video passes; the same bytes cut short
// (what a full disk leaves) or without their moov box do not.
TEST_F(VideoSinkTest, Mp4FileProblemAcceptsAWholeVideoAndRejectsCutOnes) {
  const std::string path = dir_ + "/whole.mp4";
  std::vector<std::uint8_t> grey(kVideoW * kVideoH * 3, 128);
  {
    VideoSink sink(path, kVideoW, kVideoH);
    for (int k = 0; k < 10; ++k) sink.write(grey.data());
    sink.close();
  }
  EXPECT_EQ(mp4FileProblem(path), "");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 1000u);
  const std::size_t moov = bytes.find("moov");
  ASSERT_NE(moov, std::string::npos);
  for (std::size_t keep : {bytes.size() - 1, bytes.size() / 2, std::size_t{5}}) {
    std::ofstream(dir_ + "/cut.mp4", std::ios::binary) << bytes.substr(0, keep);
    EXPECT_NE(mp4FileProblem(dir_ + "/cut.mp4"), "") << keep;
  }
  std::string renamed = bytes;
  renamed.replace(moov, 4, "free");  // the index box gone
  std::ofstream(dir_ + "/nomoov.mp4", std::ios::binary) << renamed;
  EXPECT_EQ(mp4FileProblem(dir_ + "/nomoov.mp4"), "lacks the moov (index) box");
  std::ofstream(dir_ + "/empty.mp4", std::ios::binary).flush();
  EXPECT_EQ(mp4FileProblem(dir_ + "/empty.mp4"), "is empty");
}

TEST_F(VideoSinkTest, MissingFfmpegIsAClearErrorAndLeavesNoFile) {
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "", 1);
  const std::string path = dir_ + "/video.mp4";
  try {
    VideoSink sink(path, kVideoW, kVideoH);
    setenv("PATH", saved.c_str(), 1);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    setenv("PATH", saved.c_str(), 1);
    const std::string what = e.what();
    EXPECT_NE(what.find("ffmpeg"), std::string::npos) << what;
    EXPECT_NE(what.find("PATH"), std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
  }
  EXPECT_TRUE(listDir(dir_).empty());
}

TEST_F(VideoSinkTest, OddSizeIsAClearError) {
  try {
    VideoSink sink(dir_ + "/odd.mp4", 161, 120);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("even"), std::string::npos) << what;
    EXPECT_NE(what.find("161x120"), std::string::npos) << what;
  }
  EXPECT_TRUE(listDir(dir_).empty());
}

TEST_F(VideoSinkTest, MissingDirectoryIsAClearError) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  try {
    VideoSink sink(dir_ + "/no/such/dir/v.mp4", kVideoW, kVideoH);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST_F(VideoSinkTest, DestroyedWithoutCloseLeavesNoFile) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  std::vector<std::uint8_t> grey(kVideoW * kVideoH * 3, 128);
  {
    VideoSink sink(dir_ + "/abandoned.mp4", kVideoW, kVideoH);
    for (int k = 0; k < 5; ++k) sink.write(grey.data());
  }
  EXPECT_TRUE(listDir(dir_).empty());
}

TEST_F(VideoSinkTest, FfmpegFailureIsReportedWithItsMessage) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  // An invalid encoder option makes ffmpeg exit non-zero: close() throws, no file appears.
  VideoOptions bad;
  bad.preset = "no-such-preset";
  std::vector<std::uint8_t> grey(kVideoW * kVideoH * 3, 128);
  const std::string path = dir_ + "/bad.mp4";
  VideoSink sink(path, kVideoW, kVideoH, bad);
  try {
    for (int k = 0; k < 200; ++k) sink.write(grey.data());
    sink.close();
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg failed"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fileExists(path));
  EXPECT_TRUE(listDir(dir_).empty());
}

}  // namespace
}  // namespace vmsim::render
