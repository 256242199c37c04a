# What every module shares: the input-error type the CLI turns into exit code 2, whole-file reads
# (read or mapped), atomic writes and staged folders, bounded child processes.
add_library(tgrsim_common child_process.cc input_error.cc line_process.cc mapped_file.cc name_table.cc staged_folder.cc)
add_library(tgrsim::common ALIAS tgrsim_common)
target_include_directories(tgrsim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_common PRIVATE tgrsim::options)

# The one strict YAML reader (and its writer) every YAML file goes through; a library of its own
# so that what reads no YAML links no yaml-cpp.
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(tgrsim_yaml yaml_fields.cc)
add_library(tgrsim::yaml ALIAS tgrsim_yaml)
target_link_libraries(tgrsim_yaml PUBLIC tgrsim::common yaml-cpp Eigen3::Eigen PRIVATE tgrsim::options)
