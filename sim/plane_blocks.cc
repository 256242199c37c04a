#include "sim/plane_blocks.h"

#include <algorithm>
#include <cmath>

#include <GL/gl.h>

namespace tgrsim::sim {
namespace {

// Cells per block side: a block of the hall's floor is 1.6 m square.
constexpr int kBlockCells = 8;

// The grid lines MuJoCo 2.2.2's makePlane draws along one axis of a plane of half-size `size`
// (> 0) and line spacing `spacing` (geom size[2]), with its arithmetic step for step: an even
// number of full cells of 2 x spacing in the middle, padded at both ends to the plane's edges.
std::vector<double> GridLines(double size, double spacing) {
  const double step = std::max(spacing, size / (mjMAXPLANEGRID - 2));
  int n = static_cast<int>(std::floor(size / std::max(mjMINVAL, step)));
  n = n - (n % 2);
  const double pad = size - n * step;
  n += 2;
  std::vector<double> grid(static_cast<size_t>(n) + 1, 0.0);
  for (int x = 0; x < n; ++x) {
    double left = 0.0;
    double right = 0.0;
    if (x == 0) {
      left = -size;
      right = left + pad;
    } else {
      left = -size + pad + (x - 1) * step * 2;
      right = left + (x == n - 1 ? pad : step * 2);
    }
    grid[static_cast<size_t>(x)] = left;
    grid[static_cast<size_t>(x) + 1] = std::max(left, right);
  }
  return grid;
}

// The quads of cells [x0, x1) x [y0, y1) as makePlane issues them: x outer, y inner, each quad's
// corners counter-clockwise from (x, y).
void DrawCells(const std::vector<double>& gx, const std::vector<double>& gy, size_t x0, size_t x1, size_t y0, size_t y1) {
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  for (size_t x = x0; x < x1; ++x) {
    for (size_t y = y0; y < y1; ++y) {
      glVertex3d(gx[x], gy[y], 0);
      glVertex3d(gx[x + 1], gy[y], 0);
      glVertex3d(gx[x + 1], gy[y + 1], 0);
      glVertex3d(gx[x], gy[y + 1], 0);
    }
  }
  glEnd();
}

}  // namespace

PlaneBlocks::PlaneBlocks(const mjModel& model, const mjrContext& context) {
  int plane_index = -1;
  for (int g = 0; g < model.ngeom; ++g) {
    if (model.geom_type[g] != mjGEOM_PLANE) continue;
    ++plane_index;  // as mjv_updateScene numbers planes (the scene geom's dataid)
    const mjtNum* size = model.geom_size + 3 * g;
    if (!(size[0] > 0) || !(size[1] > 0)) continue;  // infinite: MuJoCo's list re-centres it
    Plane plane;
    plane.plane_index = plane_index;
    plane.list = static_cast<unsigned int>(context.basePlane + plane_index + 1);
    plane.grid_x = GridLines(size[0], size[2]);
    plane.grid_y = GridLines(size[1], size[2]);
    const size_t nx = plane.grid_x.size() - 1;
    const size_t ny = plane.grid_y.size() - 1;
    const size_t bx = (nx + kBlockCells - 1) / kBlockCells;
    const size_t by = (ny + kBlockCells - 1) / kBlockCells;
    const GLuint first = glGenLists(static_cast<GLsizei>(bx * by));
    if (first == 0) continue;  // no lists to spare: MuJoCo's list stays
    for (size_t i = 0; i < bx; ++i) {
      for (size_t j = 0; j < by; ++j) {
        const size_t x0 = i * kBlockCells;
        const size_t x1 = std::min(nx, x0 + kBlockCells);
        const size_t y0 = j * kBlockCells;
        const size_t y1 = std::min(ny, y0 + kBlockCells);
        Block block;
        block.list = first + static_cast<GLuint>(plane.blocks.size());
        glNewList(block.list, GL_COMPILE);
        DrawCells(plane.grid_x, plane.grid_y, x0, x1, y0, y1);
        glEndList();
        const Eigen::Vector2d low(plane.grid_x[x0], plane.grid_y[y0]);
        const Eigen::Vector2d high(plane.grid_x[x1], plane.grid_y[y1]);
        block.centre_P = Eigen::Vector3d(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), 0.0);
        block.radius_m = 0.5 * (high - low).norm();
        plane.blocks.push_back(block);
      }
    }
    plane.chosen.assign(plane.blocks.size(), 1);
    planes_.push_back(std::move(plane));
  }
}

PlaneBlocks::~PlaneBlocks() {
  for (const Plane& plane : planes_) {
    if (!plane.blocks.empty()) glDeleteLists(plane.blocks.front().list, static_cast<GLsizei>(plane.blocks.size()));
  }
}

void PlaneBlocks::BuildWhole(const Plane& plane) const {
  glNewList(plane.list, GL_COMPILE);
  DrawCells(plane.grid_x, plane.grid_y, 0, plane.grid_x.size() - 1, 0, plane.grid_y.size() - 1);
  glEndList();
}

void PlaneBlocks::Choose(const mjvScene& scene, const MaySee& may_see) {
  for (Plane& plane : planes_) {
    const mjvGeom* geom = nullptr;
    for (int k = 0; k < scene.ngeom; ++k) {
      const mjvGeom& g = scene.geoms[k];
      if (g.type == mjGEOM_PLANE && g.objtype == mjOBJ_GEOM && g.dataid == plane.plane_index) {
        geom = &g;
        break;
      }
    }
    if (geom == nullptr) continue;
    // world = pos + mat x local, mat row-major (as renderGeom's glTranslatef and glMultMatrixf)
    const Eigen::Vector3d p_W(geom->pos[0], geom->pos[1], geom->pos[2]);
    Eigen::Matrix3d R_WP;
    R_WP << geom->mat[0], geom->mat[1], geom->mat[2], geom->mat[3], geom->mat[4], geom->mat[5], geom->mat[6], geom->mat[7],
        geom->mat[8];
    std::vector<char> chosen(plane.blocks.size(), 0);
    for (size_t b = 0; b < plane.blocks.size(); ++b) {
      chosen[b] = may_see(p_W + R_WP * plane.blocks[b].centre_P, plane.blocks[b].radius_m) ? 1 : 0;
    }
    if (!plane.whole && chosen == plane.chosen) continue;  // the list already draws these
    glNewList(plane.list, GL_COMPILE);
    for (size_t b = 0; b < plane.blocks.size(); ++b) {
      if (chosen[b] != 0) glCallList(plane.blocks[b].list);
    }
    glEndList();
    plane.chosen = std::move(chosen);
    plane.whole = false;
  }
}

void PlaneBlocks::ChooseAll() {
  for (Plane& plane : planes_) {
    if (plane.whole) continue;
    BuildWhole(plane);
    std::fill(plane.chosen.begin(), plane.chosen.end(), 1);
    plane.whole = true;
  }
}

int PlaneBlocks::chosen_blocks() const {
  int n = 0;
  for (const Plane& plane : planes_) n += static_cast<int>(std::count(plane.chosen.begin(), plane.chosen.end(), 1));
  return n;
}

int PlaneBlocks::total_blocks() const {
  int n = 0;
  for (const Plane& plane : planes_) n += static_cast<int>(plane.blocks.size());
  return n;
}

}  // namespace tgrsim::sim
