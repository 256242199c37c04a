#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "sim/mujoco_model.h"
#include "sim/osmesa_context.h"

namespace tgrsim::sim::testing {

// A model at rest with MuJoCo's own scene and render context on an OSMesa context of its own, drawn
// into MuJoCo's off-screen buffer (sized by the model's <visual global offwidth offheight>): for
// the tests that drive mjr_render and GL directly and compare with what MuJoCo draws. The scene is
// updated from the free camera on construction and by Aim.
struct MujocoView {
  // What mjr_readPixels gives for a rectangle: RGB bytes and float depth, rows bottom-up.
  struct Pixels {
    std::vector<unsigned char> rgb;
    std::vector<float> depth;
  };

  MujocoView(ModelPtr view_model, int max_geoms) : model(std::move(view_model)), data(MakeData(*model)) {
    mj_forward(model.get(), data.get());
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_makeScene(model.get(), &scene, max_geoms);
    mjr_makeContext(model.get(), &context, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    UpdateScene();
  }
  ~MujocoView() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
  MujocoView(const MujocoView&) = delete;
  MujocoView& operator=(const MujocoView&) = delete;

  void UpdateScene() { mjv_updateScene(model.get(), data.get(), &option, nullptr, &camera, mjCAT_ALL, &scene); }

  // Points the free camera (MuJoCo's lookat, distance, azimuth and elevation) and updates the scene.
  void Aim(double x, double y, double z, double distance, double azimuth_deg, double elevation_deg) {
    camera.lookat[0] = x;
    camera.lookat[1] = y;
    camera.lookat[2] = z;
    camera.distance = distance;
    camera.azimuth = azimuth_deg;
    camera.elevation = elevation_deg;
    UpdateScene();
  }

  // mjr_render over `rect`, in id colours with `segmentation` (the scene's flags left off after).
  void Render(const mjrRect& rect, bool segmentation = false) {
    scene.flags[mjRND_SEGMENT] = segmentation ? 1 : 0;
    scene.flags[mjRND_IDCOLOR] = segmentation ? 1 : 0;
    mjr_render(rect, &scene, &context);
    scene.flags[mjRND_SEGMENT] = 0;
    scene.flags[mjRND_IDCOLOR] = 0;
  }

  Pixels Read(const mjrRect& rect) const {
    const size_t n = static_cast<size_t>(rect.width) * static_cast<size_t>(rect.height);
    Pixels out{std::vector<unsigned char>(3 * n), std::vector<float>(n)};
    mjr_readPixels(out.rgb.data(), out.depth.data(), rect, &context);
    return out;
  }

  OsMesaContext gl;  // current before MuJoCo's context is made
  ModelPtr model;
  DataPtr data;
  mjvOption option{};
  mjvCamera camera{};
  mjvScene scene{};
  mjrContext context{};
};

}  // namespace tgrsim::sim::testing
