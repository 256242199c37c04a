# Benchmarks (Google Benchmark); not run by ctest. See docs/benchmarks.md.
add_executable(evaluate_bench metrics/evaluate_bench.cc)
target_include_directories(evaluate_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(evaluate_bench PRIVATE tgrsim::metrics tgrsim::dataset benchmark::benchmark tgrsim::options)

add_executable(render_bench sim/render_bench.cc)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(render_bench PRIVATE TGRSIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(render_bench PRIVATE tgrsim::sim benchmark::benchmark tgrsim::options)

add_executable(generate_bench harness/generate_bench.cc)
target_include_directories(generate_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(generate_bench PRIVATE TGRSIM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(generate_bench PRIVATE tgrsim::harness benchmark::benchmark tgrsim::options)

add_executable(track_bench tracker/track_bench.cc)
target_include_directories(track_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(track_bench PRIVATE tgrsim::tracker benchmark::benchmark opencv_imgcodecs opencv_imgproc tgrsim::options)
target_compile_definitions(track_bench PRIVATE TGRSIM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
