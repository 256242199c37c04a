# Trackers (plain C++, Eigen, OpenCV: crops, HOG, DNN for ONNX embedders): the DeepSORT family (TGRMPT, DeepSORT, SORT) with deep_sort's Kalman
# filter, TGRMPT's whole-body / head-shoulder pairing. Uses the SciPy-exact assignment solver.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect dnn video calib3d)
add_library(tgrsim_tracker
  appearance.cc
  byte_association.cc
  bot_sort_tracker.cc
  byte_tracker.cc
  camera_motion.cc
  deep_sort_tracker.cc
  detection.cc
  file_detections.cc
  hog_detector.cc
  learned_detector.cc
  kalman_filter.cc
  oc_sort_tracker.cc
  mot_boxes.cc
  onnx_embedder.cc
  onnx_model.cc
  pairing.cc
  registry.cc
  sequence_tracking.cc
  simulated_detector.cc)
add_library(tgrsim::tracker ALIAS tgrsim_tracker)
target_include_directories(tgrsim_tracker PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(tgrsim_tracker PRIVATE TGRSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(tgrsim_tracker
  PUBLIC tgrsim::assignment tgrsim::dataset tgrsim::common Eigen3::Eigen opencv_core opencv_objdetect
  PRIVATE opencv_imgproc opencv_imgcodecs opencv_dnn opencv_video opencv_calib3d tgrsim::options)
