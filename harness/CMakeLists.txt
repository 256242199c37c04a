# The harness: scenario files (YAML) read and validated, sequences generated (world -> renderer ->
# ground truth -> MOTChallenge sequence folder), `tgrsim run` (track, score, judge, report).
find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)  # the overlay's H.264
add_library(tgrsim_harness
  criteria.cc
  scripted_events.cc
  event_config.cc
  generate.cc
  h264_writer.cc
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
  PRIVATE tgrsim::yaml nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs opencv_videoio PkgConfig::LIBAV tgrsim::options)
