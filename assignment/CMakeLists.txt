# Rectangular linear-sum assignment, SciPy-exact; shared by metrics and the tracker.
add_library(tgrsim_assignment linear_assignment.cc)
add_library(tgrsim::assignment ALIAS tgrsim_assignment)
target_include_directories(tgrsim_assignment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_assignment PRIVATE tgrsim::options)
