# MOTChallenge / TrackEval and COCO file formats: reading, checking and writing.
add_library(tgrsim_dataset
  coco_file.cc
  feature_detections.cc
  mot_file.cc
  npy_file.cc
  seqinfo.cc
  trackeval_layout.cc)
add_library(tgrsim::dataset ALIAS tgrsim_dataset)
target_include_directories(tgrsim_dataset PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_dataset PUBLIC tgrsim::common PRIVATE nlohmann_json::nlohmann_json tgrsim::options)
