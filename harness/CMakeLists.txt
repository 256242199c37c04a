# The harness: scenario files (YAML) read and validated, sequences generated (world -> renderer ->
# ground truth -> MOTChallenge sequence folder), `tgrsim run` (track, score, judge, report).
find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(tgrsim_harness
  criteria.cc
  scripted_events.cc
  event_config.cc
  generate.cc
  head_figures.cc
  report_images.cc
  run.cc
  scenario.cc
  scene_export.cc
  sequence_files.cc
  tracking_config.cc)
add_library(tgrsim::harness ALIAS tgrsim_harness)
target_include_directories(tgrsim_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_harness
  PUBLIC tgrsim::sim tgrsim::tracker tgrsim::head_control tgrsim::assignment tgrsim::metrics tgrsim::dataset tgrsim::camera_model tgrsim::common
  PRIVATE tgrsim::yaml nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs opencv_videoio tgrsim::options)
