# Wires a run together: scenario files (YAML), sequence generation (world -> renderer -> ground
# truth -> MOTChallenge sequence folder), datasets of many groups and rounds.
find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(tgrsim_scenarios
  criteria.cc
  dataset_check.cc
  dataset_plan.cc
  event_config.cc
  experiment.cc
  experiment_report.cc
  generate.cc
  reid_crop_names.cc
  reid_data.cc
  report_images.cc
  run.cc
  scenario.cc
  sequence_files.cc
  tracking_config.cc)
add_library(tgrsim::scenarios ALIAS tgrsim_scenarios)
target_include_directories(tgrsim_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_scenarios
  PUBLIC tgrsim::sim tgrsim::tracker tgrsim::metrics tgrsim::dataset tgrsim::camera_model tgrsim::common
  PRIVATE tgrsim::yaml nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs opencv_videoio tgrsim::options)
