# The tgrsim command line. `tgrsim` is a small front that starts the program running the
# subcommand (apps/commands.h); each program links only what its commands need, and
# --as-needed keeps shared libraries nothing calls out of it (tests/apps/lean_programs_test.cc
# checks that eval and track load no MuJoCo, Mesa or video I/O).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(tgrsim_cli STATIC command_main.cc)
target_include_directories(tgrsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_cli PUBLIC CLI11::CLI11 tgrsim::common PRIVATE tgrsim::options)

# The tracking flags both tgrsim-track and tgrsim-sim take, compiled once for both.
add_library(tgrsim_tracking_flags STATIC tracking_flags.cc)
target_include_directories(tgrsim_tracking_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_tracking_flags PUBLIC tgrsim_cli tgrsim::tracker PRIVATE tgrsim::harness tgrsim::options)

add_executable(tgrsim tgrsim_main.cc)
target_include_directories(tgrsim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tgrsim PRIVATE TGRSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(tgrsim PRIVATE tgrsim::options)

add_executable(tgrsim-eval eval_main.cc eval_command.cc)
target_link_libraries(tgrsim-eval PRIVATE tgrsim_cli tgrsim::harness tgrsim::metrics tgrsim::dataset tgrsim::options)

add_executable(tgrsim-track track_main.cc track_command.cc draw_command.cc reid_eval_command.cc det_eval_command.cc)
target_link_libraries(tgrsim-track PRIVATE tgrsim_tracking_flags tgrsim_cli tgrsim::tracker tgrsim::harness tgrsim::dataset_builder
  tgrsim::metrics tgrsim::dataset nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs tgrsim::options)

add_executable(tgrsim-sim sim_main.cc experiment_command.cc generate_command.cc render_command.cc run_command.cc
  scene_command.cc search_command.cc)
target_link_libraries(tgrsim-sim PRIVATE tgrsim_tracking_flags tgrsim_cli tgrsim::search tgrsim::experiment tgrsim::dataset_builder tgrsim::harness
  tgrsim::tracker tgrsim::metrics tgrsim::dataset tgrsim::sim tgrsim::camera_model opencv_imgproc opencv_imgcodecs tgrsim::options)

foreach(program tgrsim-eval tgrsim-track tgrsim-sim)
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR})
  # one unity batch per program: CLI11 (about 5 s of parsing) and the libraries' headers once, not
  # once per command (docs/building.md)
  set_target_properties(${program} PROPERTIES UNITY_BUILD ${TGRSIM_UNITY} UNITY_BUILD_BATCH_SIZE 6)
  target_link_options(${program} PRIVATE LINKER:--as-needed)
  add_dependencies(tgrsim ${program})
endforeach()

# The front and the evaluator start often and load nothing else: libstdc++ linked in saves
# resolving its symbols at every start.
foreach(program tgrsim tgrsim-eval)
  target_link_options(${program} PRIVATE -static-libstdc++ -static-libgcc)
endforeach()

