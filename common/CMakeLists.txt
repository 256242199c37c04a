# What every module shares: the input-error type the CLI turns into exit code 2, whole-file reads
# (read or mapped) and atomic writes.
add_library(tgrsim_common input_error.cc mapped_file.cc name_table.cc staged_folder.cc)
add_library(tgrsim::common ALIAS tgrsim_common)
target_include_directories(tgrsim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_common PRIVATE tgrsim::options)
