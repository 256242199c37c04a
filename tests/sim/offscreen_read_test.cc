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

#include "sim/mujoco_guard.h"
#include "sim/mujoco_model.h"
#include "sim/osmesa_context.h"
#include "test_scene.h"

namespace tgrsim::sim {
namespace {

constexpr int kReadWidthPx = 320;
constexpr int kReadHeightPx = 240;

// The test room from a free camera inside it (floor, walls, people, near and far), in colour and in
// id colours; each read of ours against mjr_readPixels' RGB and float reads, which convert in GL.
class OffscreenReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromFile(testing::kTestRoomPath);
    model_->vis.global.offwidth = kReadWidthPx;
    model_->vis.global.offheight = kReadHeightPx;
    model_->vis.quality.offsamples = 0;
    data_ = MakeData(*model_);
    mj_forward(model_.get(), data_.get());
    mjv_defaultOption(&option_);
    mjv_defaultCamera(&camera_);
    camera_.lookat[0] = 1.5;  // inside the room, looking down past people at the floor and a wall
    camera_.lookat[1] = 0.0;
    camera_.lookat[2] = 0.6;
    camera_.distance = 1.8;
    camera_.azimuth = 10.0;
    camera_.elevation = -25.0;
    mjv_defaultScene(&scene_);
    mjr_defaultContext(&context_);
    mjv_makeScene(model_.get(), &scene_, 200);
    mjr_makeContext(model_.get(), &context_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  }
  void TearDown() override {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }

  void Render(bool segmentation) {
    scene_.flags[mjRND_SEGMENT] = segmentation ? 1 : 0;
    scene_.flags[mjRND_IDCOLOR] = segmentation ? 1 : 0;
    mjr_render(kView, &scene_, &context_);
  }

  // Every pixel of our reads against MuJoCo's: the same colour bytes, the same depth floats to the
  // bit. Returns how many distinct depths the view holds.
  size_t ExpectSameAsMujocosRead() {
    const size_t n = static_cast<size_t>(kReadWidthPx) * kReadHeightPx;
    std::vector<unsigned char> rgb(3 * n);
    std::vector<float> depth(n);
    mjr_readPixels(rgb.data(), depth.data(), kView, &context_);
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
  OsMesaContext gl_;  // current before MuJoCo's context is made
  ModelPtr model_;
  DataPtr data_;
  mjvOption option_{};
  mjvCamera camera_{};
  mjvScene scene_{};
  mjrContext context_{};
};

TEST_F(OffscreenReadTest, ColourAndDepthAsMujocosReadsGiveThem) {
  Render(false);
  EXPECT_GT(ExpectSameAsMujocosRead(), 5000u);  // a view of many depths, not a flat wall
}

TEST_F(OffscreenReadTest, IdColoursAsMujocosReadsGiveThem) {
  Render(true);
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
