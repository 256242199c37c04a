#include "sim/plane_blocks.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "mujoco_view.h"
#include "sim/mujoco_model.h"

namespace tgrsim::sim {
namespace {

// A textured floor of finite size (some 3,000 grid cells), a tilted finite plane and an infinite
// plane (left to MuJoCo), a box standing on the floor, lit; looked at obliquely from above.
constexpr const char* kPlanesXml = R"(
<mujoco model="plane_blocks">
  <visual><global offwidth="320" offheight="240"/><quality offsamples="0"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.6 0.6 0.6" rgb2="0.3 0.3 0.3" width="64" height="64"/>
    <material name="floor" texture="grid" texrepeat="6 4"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 5" dir="0.2 0.3 -1" specular="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" size="6 4 0.05" material="floor"/>
    <geom name="ramp" type="plane" pos="2 -1 0.4" euler="20 10 30" size="1.5 0.7 0.1" rgba="0.3 0.6 0.8 1"/>
    <geom name="far" type="plane" pos="0 0 -0.5" size="0 0 1" rgba="0.5 0.3 0.2 1"/>
    <geom name="box" type="box" pos="0.5 0.5 0.3" size="0.3 0.3 0.3" rgba="0.8 0.2 0.2 1"/>
  </worldbody>
</mujoco>)";

constexpr int kPlaneWidthPx = 320;
constexpr int kPlaneHeightPx = 240;

class PlaneBlocksTest : public ::testing::Test {
 protected:
  PlaneBlocksTest() { view_.Aim(1.0, 0.0, 0.0, 4.0, 35.0, -30.0); }

  using Image = testing::MujocoView::Pixels;
  Image Render(bool segmentation = false) {
    const mjrRect view{0, 0, kPlaneWidthPx, kPlaneHeightPx};
    view_.Render(view, segmentation);
    return view_.Read(view);
  }
  static void ExpectSame(const Image& a, const Image& b) {
    EXPECT_EQ(std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size()), 0) << "colours differ";
    EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0) << "depths differ";
  }

  testing::MujocoView view_{LoadModelFromXml(kPlanesXml, "plane_blocks"), 100};
  mjvScene& scene_ = view_.scene;
  const mjrContext& context_ = view_.context;
  const mjModel& model_ = *view_.model;
  const mjData& data_ = *view_.data;
  // after view_: its lists are freed first, in the GL context
  std::unique_ptr<PlaneBlocks> blocks_;
};

// Every block drawn through the block lists, and the whole list rebuilt: MuJoCo's images to the
// bit, in colour and in id colours.
TEST_F(PlaneBlocksTest, BlocksAndTheRebuiltListDrawWhatMujocosListDraws) {
  for (const bool segmentation : {false, true}) {
    SCOPED_TRACE(segmentation ? "segmentation" : "colour");
    const Image mujocos = Render(segmentation);
    blocks_ = std::make_unique<PlaneBlocks>(model_, context_);
    // MuJoCo's grid: an even number of 2 x size[2] cells and a pad cell at each end. Floor:
    // 6 / 0.05 = 120 + 2 = 122 cells -> 16 blocks of 8, 4 / 0.05 = 80 + 2 = 82 -> 11; ramp:
    // 1.5 / 0.1 = 15 -> 14 + 2 = 16 -> 2, 0.7 / 0.1 = 7 -> 6 + 2 = 8 -> 1; the infinite plane none
    EXPECT_EQ(blocks_->total_blocks(), 16 * 11 + 2 * 1);
    blocks_->Choose(scene_, [](const Eigen::Vector3d&, double) { return true; });
    ExpectSame(Render(segmentation), mujocos);
    blocks_->ChooseAll();
    ExpectSame(Render(segmentation), mujocos);
    blocks_.reset();
  }
}

// The blocks the predicate is asked about lie on their planes, within their extents, in the world
// frame of mjData's geom poses (a tilted plane included): the frame Choose culls them in.
TEST_F(PlaneBlocksTest, BlockSpheresLieOnTheirPlanesInTheWorld) {
  blocks_ = std::make_unique<PlaneBlocks>(model_, context_);
  struct Frame {
    Eigen::Vector3d p_W, x_W, y_W, z_W;
    double half_x, half_y;
  };
  std::vector<Frame> planes;
  for (const char* name : {"floor", "ramp"}) {
    const int g = mj_name2id(&model_, mjOBJ_GEOM, name);
    const mjtNum* R = data_.geom_xmat + 9 * g;  // row-major: columns are the geom's axes
    planes.push_back({Eigen::Vector3d(data_.geom_xpos[3 * g], data_.geom_xpos[3 * g + 1], data_.geom_xpos[3 * g + 2]),
                      Eigen::Vector3d(R[0], R[3], R[6]), Eigen::Vector3d(R[1], R[4], R[7]), Eigen::Vector3d(R[2], R[5], R[8]),
                      model_.geom_size[3 * g], model_.geom_size[3 * g + 1]});
  }
  int on_floor = 0;
  int on_ramp = 0;
  int elsewhere = 0;
  blocks_->Choose(scene_, [&](const Eigen::Vector3d& centre_W, double radius_m) {
    bool found = false;
    for (size_t k = 0; k < planes.size() && !found; ++k) {
      const Frame& f = planes[k];
      const Eigen::Vector3d d = centre_W - f.p_W;
      if (std::abs(d.dot(f.z_W)) < 1e-5 && std::abs(d.dot(f.x_W)) < f.half_x && std::abs(d.dot(f.y_W)) < f.half_y &&
          radius_m < f.half_x + f.half_y) {
        (k == 0 ? on_floor : on_ramp) += 1;
        found = true;
      }
    }
    if (!found) ++elsewhere;
    return true;
  });
  EXPECT_EQ(on_floor, 16 * 11);
  EXPECT_EQ(on_ramp, 2);
  EXPECT_EQ(elsewhere, 0);
}

// Left-out blocks are not drawn (what was floor there is now the infinite plane below it), and
// the blocks kept look as before.
TEST_F(PlaneBlocksTest, LeftOutBlocksAreNotDrawn) {
  const Image mujocos = Render();
  blocks_ = std::make_unique<PlaneBlocks>(model_, context_);
  int kept = 0;
  blocks_->Choose(scene_, [&](const Eigen::Vector3d& centre_W, double radius_m) {
    EXPECT_GT(radius_m, 0.0);
    const bool keep = centre_W.x() < 1.0;
    kept += keep ? 1 : 0;
    return keep;
  });
  EXPECT_EQ(blocks_->chosen_blocks(), kept);
  EXPECT_LT(kept, blocks_->total_blocks());
  const Image part = Render();
  int changed = 0;
  for (size_t p = 0; p < part.depth.size(); ++p) changed += part.depth[p] != mujocos.depth[p] ? 1 : 0;
  EXPECT_GT(changed, 1000);
  blocks_->ChooseAll();
  ExpectSame(Render(), mujocos);
}

}  // namespace
}  // namespace tgrsim::sim
