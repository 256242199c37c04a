# The paper's experiment (`tgrsim experiment`, experiments/*.yaml): every variant of Tables II-V and
# Fig. 4 on a dataset plan's test split, cached stage by stage, and its report.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(tgrsim_experiment
  experiment.cc
  experiment_report.cc)
add_library(tgrsim::experiment ALIAS tgrsim_experiment)
target_include_directories(tgrsim_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_experiment
  PUBLIC tgrsim::dataset_builder tgrsim::harness
  PRIVATE tgrsim::yaml nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs tgrsim::options)
