# The tgrsim command line: parses arguments, calls the libraries, prints.
add_executable(tgrsim
  eval_command.cc
  tgrsim_main.cc)
target_include_directories(tgrsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim PRIVATE tgrsim::metrics tgrsim::dataset CLI11::CLI11 tgrsim::options)
