# Tracking metrics exactly as TrackEval and the TGRMPT authors' evaluator compute them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(tgrsim_metrics
  box_iou.cc
  clear.cc
  detection_ap.cc
  eval_sequence.cc
  evaluator.cc
  hota.cc
  id_events.cc
  identity.cc
  numpy_sum.cc
  reid_metrics.cc
  report.cc
  tgr_hota.cc)
add_library(tgrsim::metrics ALIAS tgrsim_metrics)
target_include_directories(tgrsim_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_metrics
  PUBLIC tgrsim::dataset tgrsim::assignment nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE tgrsim::options Threads::Threads)
