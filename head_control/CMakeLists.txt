# Head controllers (plain C++, Eigen, the camera model): what steers the robot's head in closed loop
# from the tracker's output, and the external controller command.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(tgrsim_head_control
  command_controller.cc
  follow_group.cc
  follow_person.cc
  head_geometry.cc
  registry.cc
  scan.cc)
add_library(tgrsim::head_control ALIAS tgrsim_head_control)
target_include_directories(tgrsim_head_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_head_control
  PUBLIC tgrsim::camera_model tgrsim::common Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json tgrsim::options)
