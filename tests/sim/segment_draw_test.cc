#include "sim/segment_draw.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mujoco_view.h"
#include "sim/mujoco_model.h"

namespace tgrsim::sim {
namespace {

// Every geom type DrawSegmentIds draws, overlapping one another in front of the camera, on a
// textured floor (a plane), lit: the id colours must not depend on any of that.
constexpr const char* kShapesXml = R"(
<mujoco model="segment_shapes">
  <visual><global offwidth="320" offheight="240"/><quality offsamples="0"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.6 0.6 0.6" rgb2="0.3 0.3 0.3" width="64" height="64"/>
    <material name="floor" texture="grid" texrepeat="4 4"/>
    <mesh name="tetra" vertex="0 0 0  0.3 0 0  0 0.3 0  0 0 0.3"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 5" dir="0.2 0.3 -1"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="floor"/>
    <geom name="box" type="box" pos="1.5 -0.4 0.3" size="0.2 0.3 0.3" euler="0 0 30" rgba="0.8 0.2 0.2 1"/>
    <geom name="sphere" type="sphere" pos="1.8 0 0.5" size="0.25" rgba="0.2 0.8 0.2 1"/>
    <geom name="ellipsoid" type="ellipsoid" pos="1.4 0.4 0.6" size="0.1 0.2 0.3" rgba="0.2 0.2 0.8 1"/>
    <geom name="cylinder" type="cylinder" pos="2.2 0.5 0.4" size="0.15 0.4" rgba="0.8 0.8 0.2 1"/>
    <geom name="capsule" type="capsule" fromto="1.2 -0.2 0.2 1.6 0.3 0.9" size="0.08" rgba="0.8 0.2 0.8 1"/>
    <geom name="transparent" type="capsule" fromto="1.0 -0.6 0.5 1.0 0.6 0.5" size="0.05" rgba="0.2 0.8 0.8 0.4"/>
    <geom name="tetra" type="mesh" mesh="tetra" pos="1.1 0.1 0.7" rgba="0.5 0.5 0.5 1"/>
  </worldbody>
</mujoco>)";

constexpr int kWidthPx = 320;
constexpr int kHeightPx = 240;

// A GL camera at p looking along `forward`, frustum with an off-centre shift as the cube faces use.
void SetEyes(mjvScene& scene, const float p[3], const float forward[3], const float up[3], float centre) {
  for (mjvGLCamera& eye : scene.camera) {
    std::memcpy(eye.pos, p, sizeof(eye.pos));
    std::memcpy(eye.forward, forward, sizeof(eye.forward));
    std::memcpy(eye.up, up, sizeof(eye.up));
    eye.frustum_near = 0.05f;
    eye.frustum_far = 50.0f;
    eye.frustum_center = centre;
    eye.frustum_bottom = -0.04f;
    eye.frustum_top = 0.04f;
  }
}

using Buffers = testing::MujocoView::Pixels;

class SegmentDrawTest : public ::testing::Test {
 protected:
  // MuJoCo's own segmentation pass over the whole viewport: the reference.
  Buffers MujocoIds() {
    view_.Render(kViewport, /*segmentation=*/true);
    return view_.Read(kViewport);
  }

  // The colour pass: what lies in the buffer before DrawSegmentIds draws over part of it.
  Buffers ColourImage() {
    view_.Render(kViewport);
    return view_.Read(kViewport);
  }

  static constexpr mjrRect kViewport{0, 0, kWidthPx, kHeightPx};
  testing::MujocoView view_{LoadModelFromXml(kShapesXml, "segment_shapes"), 100};
  mjvScene& scene_ = view_.scene;
  const mjrContext& context_ = view_.context;
};

// Inside the scissor every id colour and depth is mjr_render's to the bit; outside it the colour
// pass's pixels stay; through a centred and an off-centre frustum, and from below the floor (the
// plane then drawn with its front faces culled).
TEST_F(SegmentDrawTest, InsideTheScissorTheIdsAndDepthsAreMujocosAndOutsideNothingChanges) {
  struct View {
    const char* name;
    float p[3];
    float forward[3];
    float centre;
  };
  const std::vector<View> views = {{"level, centred", {0.0f, 0.0f, 0.6f}, {1.0f, 0.0f, 0.0f}, 0.0f},
                                   {"looking down, off-centre", {0.2f, -0.3f, 1.2f}, {1.0f, 0.2f, -0.5f}, 0.02f},
                                   {"from below the floor", {0.5f, 0.0f, -0.4f}, {1.0f, 0.0f, 0.35f}, -0.01f}};
  const float up[3] = {0.0f, 0.0f, 1.0f};
  const mjrRect scissor{70, 40, 150, 130};
  for (const View& view : views) {
    SCOPED_TRACE(view.name);
    SetEyes(scene_, view.p, view.forward, up, view.centre);
    const Buffers reference = MujocoIds();
    const Buffers before = ColourImage();
    ASSERT_TRUE(CanDrawSegmentIds(scene_, {scene_.geoms, static_cast<size_t>(scene_.ngeom)}));
    DrawSegmentIds(kViewport, scissor, scene_, {scene_.geoms, static_cast<size_t>(scene_.ngeom)}, context_);
    const Buffers after = view_.Read(kViewport);
    int inside_ids = 0;
    int geoms_seen = 0;
    std::vector<char> seen(static_cast<size_t>(scene_.ngeom) + 1, 0);
    for (int y = 0; y < kHeightPx; ++y) {
      for (int x = 0; x < kWidthPx; ++x) {
        const size_t p = static_cast<size_t>(y) * kWidthPx + x;
        const bool inside =
            x >= scissor.left && x < scissor.left + scissor.width && y >= scissor.bottom && y < scissor.bottom + scissor.height;
        const Buffers& expected = inside ? reference : before;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(after.rgb[3 * p + c], expected.rgb[3 * p + c]) << "pixel " << x << ", " << y;
        ASSERT_EQ(std::memcmp(&after.depth[p], &expected.depth[p], sizeof(float)), 0) << "pixel " << x << ", " << y;
        if (inside) {
          const int id = reference.rgb[3 * p] + 256 * reference.rgb[3 * p + 1] + 65536 * reference.rgb[3 * p + 2];
          if (id > 0) ++inside_ids;
          if (id > 0 && id <= scene_.ngeom && seen[static_cast<size_t>(id)] == 0) {
            seen[static_cast<size_t>(id)] = 1;
            ++geoms_seen;
          }
        }
      }
    }
    EXPECT_GT(inside_ids, scissor.width * scissor.height / 4);  // the shapes are in the scissor
    EXPECT_GE(geoms_seen, 2);
  }
}

// Only the geoms given are drawn: a geom left out leaves what lies behind it.
TEST_F(SegmentDrawTest, DrawsOnlyTheGeomsGiven) {
  const float p[3] = {0.0f, 0.0f, 0.6f};
  const float forward[3] = {1.0f, 0.0f, 0.0f};
  const float up[3] = {0.0f, 0.0f, 1.0f};
  SetEyes(scene_, p, forward, up, 0.0f);
  const int sphere = mj_name2id(view_.model.get(), mjOBJ_GEOM, "sphere");
  std::vector<mjvGeom> without_sphere;
  for (int k = 0; k < scene_.ngeom; ++k) {
    if (!(scene_.geoms[k].objtype == mjOBJ_GEOM && scene_.geoms[k].objid == sphere)) without_sphere.push_back(scene_.geoms[k]);
  }
  ASSERT_EQ(static_cast<int>(without_sphere.size()), scene_.ngeom - 1);
  DrawSegmentIds(kViewport, kViewport, scene_, without_sphere, context_);
  const Buffers out = view_.Read(kViewport);
  int sphere_pixels = 0;
  int pixels = 0;
  for (size_t q = 0; q < out.depth.size(); ++q) {
    const int id = out.rgb[3 * q] + 256 * out.rgb[3 * q + 1] + 65536 * out.rgb[3 * q + 2];
    if (id == 0) continue;
    ++pixels;
    const mjvGeom& geom = scene_.geoms[id - 1];
    if (geom.objtype == mjOBJ_GEOM && geom.objid == sphere) ++sphere_pixels;
  }
  EXPECT_GT(pixels, 0);
  EXPECT_EQ(sphere_pixels, 0);
}

// Geom types it does not draw, and a model transform, are refused: mjr_render draws those.
TEST_F(SegmentDrawTest, RefusesWhatItDoesNotDraw) {
  std::vector<mjvGeom> geoms(scene_.geoms, scene_.geoms + scene_.ngeom);
  EXPECT_TRUE(CanDrawSegmentIds(scene_, geoms));
  for (const int type : {mjGEOM_HFIELD, mjGEOM_LINE, mjGEOM_ARROW, mjGEOM_SKIN}) {
    std::vector<mjvGeom> with_other = geoms;
    with_other.back().type = type;
    EXPECT_FALSE(CanDrawSegmentIds(scene_, with_other)) << "type " << type;
  }
  scene_.enabletransform = 1;
  EXPECT_FALSE(CanDrawSegmentIds(scene_, geoms));
  scene_.enabletransform = 0;
}

}  // namespace
}  // namespace tgrsim::sim
