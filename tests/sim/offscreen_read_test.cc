#include "sim/offscreen_read.h"

#define GL_GLEXT_PROTOTYPES
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include "mujoco_view.h"
#include "sim/mujoco_guard.h"
#include "sim/mujoco_model.h"
#include "test_scene.h"

namespace tgrsim::sim {
namespace {

constexpr int kReadWidthPx = 320;
constexpr int kReadHeightPx = 240;

// The test room from a free camera inside it (floor, walls, people, near and far), in colour and in
// id colours; each read of ours against mjr_readPixels' RGB and float reads, which convert in GL.
// The test room at 320 x 240, no MSAA.
ModelPtr SmallTestRoom() {
  ModelPtr model = LoadModelFromFile(testing::kTestRoomPath);
  model->vis.global.offwidth = kReadWidthPx;
  model->vis.global.offheight = kReadHeightPx;
  model->vis.quality.offsamples = 0;
  return model;
}

class OffscreenReadTest : public ::testing::Test {
 protected:
  OffscreenReadTest() {
    view_.Aim(1.5, 0.0, 0.6, 1.8, 10.0, -25.0);  // inside the room, looking down past people at the floor and a wall
  }

  // Every pixel of our reads against MuJoCo's: the same colour bytes, the same depth floats to the
  // bit. Returns how many distinct depths the view holds.
  size_t ExpectSameAsMujocosRead() {
    const size_t n = static_cast<size_t>(kReadWidthPx) * kReadHeightPx;
    const testing::MujocoView::Pixels mujocos = view_.Read(kView);
    const std::vector<unsigned char>& rgb = mujocos.rgb;
    const std::vector<float>& depth = mujocos.depth;
    std::vector<unsigned char> rgba(4 * n);
    std::vector<uint32_t> packed(n);
    ReadOffscreenRgba(kView, context_, rgba.data());
    ReadOffscreenDepthStencil(kView, context_, packed.data());
    int colour_mismatches = 0;
    int depth_mismatches = 0;
    std::set<float> depths;
    for (size_t p = 0; p < n; ++p) {
      if (std::memcmp(&rgb[3 * p], &rgba[4 * p], 3) != 0) ++colour_mismatches;
      const float ours = DepthOfPacked(packed[p]);
      if (std::memcmp(&ours, &depth[p], sizeof(float)) != 0) ++depth_mismatches;
      depths.insert(depth[p]);
    }
    EXPECT_EQ(colour_mismatches, 0);
    EXPECT_EQ(depth_mismatches, 0);
    return depths.size();
  }

  static constexpr mjrRect kView{0, 0, kReadWidthPx, kReadHeightPx};
  testing::MujocoView view_{SmallTestRoom(), 200};
  const mjrContext& context_ = view_.context;
};

TEST_F(OffscreenReadTest, ColourAndDepthAsMujocosReadsGiveThem) {
  view_.Render(kView);
  EXPECT_GT(ExpectSameAsMujocosRead(), 5000u);  // a view of many depths, not a flat wall
}

TEST_F(OffscreenReadTest, IdColoursAsMujocosReadsGiveThem) {
  view_.Render(kView, /*segmentation=*/true);
  EXPECT_GT(ExpectSameAsMujocosRead(), 5000u);
}

// Depths across the whole 24-bit range, written into the buffer (glDrawPixels stores nearly every
// value it is given) and read both ways: DepthOfPacked gives what GL's float read gives, to the bit.
TEST_F(OffscreenReadTest, EveryStoredDepthConvertsAsGlsFloatRead) {
  const size_t n = static_cast<size_t>(kReadWidthPx) * kReadHeightPx;
  std::vector<uint32_t> written(n);
  std::vector<uint32_t> packed(n);
  std::vector<float> depth(n);
  std::vector<bool> stored(1u << 24, false);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, context_.offFBO);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  int mismatches = 0;
  uint32_t first_mismatch = 0;
  for (uint32_t start = 0; start < (1u << 24); start += static_cast<uint32_t>(n)) {
    for (size_t p = 0; p < n; ++p) written[p] = std::min<uint32_t>(start + static_cast<uint32_t>(p), 0xFFFFFFu) << 8;
    glWindowPos2i(0, 0);
    glDrawPixels(kReadWidthPx, kReadHeightPx, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, written.data());
    ReadOffscreenDepthStencil(kView, context_, packed.data());
    mjr_readPixels(nullptr, depth.data(), kView, &context_);
    for (size_t p = 0; p < n; ++p) {
      stored[packed[p] >> 8] = true;
      const float ours = DepthOfPacked(packed[p]);
      if (std::memcmp(&ours, &depth[p], sizeof(float)) != 0 && mismatches++ == 0) first_mismatch = packed[p] >> 8;
    }
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(mismatches, 0) << "first at depth " << first_mismatch;
  const auto covered = std::count(stored.begin(), stored.end(), true);
  std::printf("%ld of the 2^24 depths stored and compared\n", static_cast<long>(covered));
  EXPECT_GT(covered, 15000000);
}

TEST_F(OffscreenReadTest, FarPlaneAndNearestDepthsConvertAsGlDoes) {
  EXPECT_EQ(DepthOfPacked(0xFFFFFF00u), 1.0f);  // cleared: the far plane
  EXPECT_EQ(DepthOfPacked(0xFFFFFFFFu), 1.0f);  // stencil bits are not depth
  EXPECT_EQ(DepthOfPacked(0x000000FFu), 0.0f);
  EXPECT_LT(DepthOfPacked(0xFFFFFE00u), 1.0f);  // the last step below the far plane stays below it
  EXPECT_FLOAT_EQ(DepthOfPacked(0x80000000u), static_cast<float>(8388608.0 / 16777215.0));
}

TEST_F(OffscreenReadTest, AGlErrorIsReported) {
  std::vector<unsigned char> rgba(4);
  try {
    ReadOffscreenRgba(mjrRect{0, 0, -1, 1}, context_, rgba.data());
    FAIL() << "a negative width was read";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("OpenGL error 0x0501"), std::string::npos) << e.what();  // GL_INVALID_VALUE
  }
}

}  // namespace
}  // namespace tgrsim::sim
