# Falsification search (`tgrsim search`, docs/search.md): search spaces over scenario keys, samplers
# (halton, cross_entropy, random), runs in memory, shrinking, results and the report.
find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(tgrsim_search
  evaluation.cc
  report.cc
  sampler.cc
  search.cc
  shrink.cc
  space.cc)
add_library(tgrsim::search ALIAS tgrsim_search)
target_include_directories(tgrsim_search PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_search
  PUBLIC tgrsim::harness tgrsim::yaml tgrsim::common
  PRIVATE nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs tgrsim::options)
