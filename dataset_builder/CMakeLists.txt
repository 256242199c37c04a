# TGRDB-like datasets built from a base scenario: the plan (groups x rounds, train/test split,
# shards), `tgrsim dataset --check`, the re-id crop sets of `tgrsim reid-data` and the
# detector training frames of `tgrsim det-data`.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(tgrsim_dataset_builder
  dataset_check.cc
  dataset_plan.cc
  det_data.cc
  reid_crop_names.cc
  reid_data.cc)
add_library(tgrsim::dataset_builder ALIAS tgrsim_dataset_builder)
target_include_directories(tgrsim_dataset_builder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_dataset_builder
  PUBLIC tgrsim::harness
  PRIVATE tgrsim::yaml nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs tgrsim::options)
