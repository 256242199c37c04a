#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace tgrsim::sim {

// MuJoCo 2.2.2 draws a plane geom of finite size with one display list of its whole rendering
// grid (render_context.c, makePlane: GL_QUADS between grid lines size[2] apart, normal +z), in
// every view, whatever part of it the view can see: the hall's floor is some 7,700 quads in each
// cube face. PlaneBlocks rebuilds those quads, with MuJoCo's grid arithmetic, as display lists of
// blocks of cells, and makes the plane's own list (the one mjr_render calls) call only the blocks a
// view can see. The vertices are MuJoCo's, each quad drawn as MuJoCo draws it; a block left out
// lies wholly outside the view, so the images do not change (FaceCullingTest and PlaneBlocksTest
// compare them with MuJoCo's list to the bit). Planes of infinite size keep MuJoCo's list.
//
// Made, used and freed in the GL context that made `context`, current on the calling thread.
class PlaneBlocks {
 public:
  PlaneBlocks(const mjModel& model, const mjrContext& context);
  ~PlaneBlocks();
  PlaneBlocks(const PlaneBlocks&) = delete;
  PlaneBlocks& operator=(const PlaneBlocks&) = delete;

  // Whether a block, bounded by the sphere of this centre (world frame) and radius, may be seen.
  using MaySee = std::function<bool(const Eigen::Vector3d& centre_W, double radius_m)>;

  // Makes each plane's list draw only the blocks `may_see` keeps, placed by the plane's geom in
  // `scene` (its pose this frame); a plane not in the scene is left as it is.
  void Choose(const mjvScene& scene, const MaySee& may_see);

  // Makes each plane's list MuJoCo's own again: every quad in one GL_QUADS batch.
  void ChooseAll();

  // Blocks the lists draw as last chosen, and all blocks, summed over the planes.
  int chosen_blocks() const;
  int total_blocks() const;

 private:
  struct Block {
    unsigned int list{0};
    Eigen::Vector3d centre_P;  // in the plane's frame (z = 0)
    double radius_m{0.0};
  };
  struct Plane {
    int plane_index{0};          // among the model's planes: the scene geom's dataid
    unsigned int list{0};        // MuJoCo's list for it, rebuilt by Choose and ChooseAll
    std::vector<double> grid_x;  // grid lines (MuJoCo's numbers), nn + 1 of them
    std::vector<double> grid_y;
    std::vector<Block> blocks;
    std::vector<char> chosen;  // per block, as the list was last built
    bool whole{true};          // the list is MuJoCo's single batch
  };
  void BuildWhole(const Plane& plane) const;

  std::vector<Plane> planes_;
};

}  // namespace tgrsim::sim
