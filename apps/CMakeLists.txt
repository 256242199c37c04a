# The tgrsim command line: parses arguments, calls the libraries, prints.
add_executable(tgrsim
  eval_command.cc
  render_command.cc
  tgrsim_main.cc)
target_include_directories(tgrsim PRIVATE ${PROJECT_SOURCE_DIR})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# the render command uses sim directly until scenarios/ exists to wire runs together
target_link_libraries(tgrsim PRIVATE tgrsim::metrics tgrsim::dataset tgrsim::sim tgrsim::camera_model
  opencv_imgproc opencv_imgcodecs CLI11::CLI11 tgrsim::options)
