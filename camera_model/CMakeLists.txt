# Camera models (plain C++ and Eigen): projection, unprojection, intrinsics YAML, cube-map LUT.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
add_library(tgrsim_camera_model
  camera_intrinsics.cc
  camera_model.cc
  cube_map.cc)
add_library(tgrsim::camera_model ALIAS tgrsim_camera_model)
target_include_directories(tgrsim_camera_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_camera_model
  PUBLIC tgrsim::common Eigen3::Eigen
  PRIVATE tgrsim::yaml tgrsim::options Threads::Threads)
