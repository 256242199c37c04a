# libFuzzer targets for the parsers (TGRSIM_FUZZ=ON with clang; preset `fuzz`, script
# scripts/fuzz.sh). Every library is compiled with -fsanitize=fuzzer-no-link so that the fuzzer
# sees the parsers' branches; each target calls the entry point the programs use.
function(tgrsim_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} tgrsim::options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

tgrsim_add_fuzzer(fuzz_mot_text LIBS tgrsim::dataset)
tgrsim_add_fuzzer(fuzz_seqinfo LIBS tgrsim::dataset)
tgrsim_add_fuzzer(fuzz_npy LIBS tgrsim::dataset)
tgrsim_add_fuzzer(fuzz_yaml LIBS tgrsim::experiment tgrsim::harness tgrsim::camera_model)
tgrsim_add_fuzzer(fuzz_seqmap LIBS tgrsim::dataset)
tgrsim_add_fuzzer(fuzz_tracker_output LIBS tgrsim::harness)
