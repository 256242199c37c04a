# The tgrsim command line: parses arguments, calls the libraries, prints.
add_executable(tgrsim
  draw_command.cc
  eval_command.cc
  generate_command.cc
  reid_eval_command.cc
  render_command.cc
  run_command.cc
  tgrsim_main.cc
  track_command.cc
  tracking_flags.cc)
target_include_directories(tgrsim PRIVATE ${PROJECT_SOURCE_DIR})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(tgrsim PRIVATE tgrsim::tracker tgrsim::scenarios tgrsim::metrics tgrsim::dataset tgrsim::sim tgrsim::camera_model
  opencv_imgproc opencv_imgcodecs CLI11::CLI11 tgrsim::options)
