# Benchmarks (Google Benchmark); not run by ctest. See docs/benchmarks.md.
add_executable(evaluate_bench metrics/evaluate_bench.cc)
target_include_directories(evaluate_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(evaluate_bench PRIVATE tgrsim::metrics tgrsim::dataset benchmark::benchmark tgrsim::options)
