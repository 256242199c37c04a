# The only module that touches MuJoCo and OpenGL: model handles, error routing, OSMesa context,
# fisheye renderer.
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(tgrsim_sim
  atlas_remap.cc
  fisheye_renderer.cc
  frames.cc
  gait.cc
  ground_truth.cc
  hall.cc
  head_motion.cc
  keyframes.cc
  mujoco_guard.cc
  mujoco_model.cc
  offscreen_read.cc
  osmesa_context.cc
  person.cc
  plane_blocks.cc
  render_images.cc
  robot.cc
  script.cc
  segment_draw.cc
  social_force.cc
  tour.cc
  visitors.cc
  world.cc)
add_library(tgrsim::sim ALIAS tgrsim_sim)
target_include_directories(tgrsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_sim
  PUBLIC tgrsim::camera_model tgrsim::common mujoco::mujoco opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs PkgConfig::OSMESA tgrsim::options)
