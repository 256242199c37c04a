# Unit tests: one test file per source file, discovered by ctest and labelled by kind.
add_library(tgrsim_test_support INTERFACE)
target_include_directories(tgrsim_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tgrsim_test_support INTERFACE
  TGRSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TGRSIM_FIXTURE_DIR="${CMAKE_BINARY_DIR}/test-fixtures")  # sequences generated once per build (tests/apps/cli_test_support.h)
target_link_libraries(tgrsim_test_support INTERFACE GTest::gtest GTest::gmock GTest::gtest_main tgrsim::options)

# tgrsim_add_test(NAME SOURCES... LIBS... [LABEL label]) adds one gtest executable.
function(tgrsim_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE tgrsim_test_support ${ARG_LIBS})
  # one translation unit per batch of sources: the GoogleTest and library headers are parsed and
  # their templates instantiated once per batch instead of once per file (docs/building.md)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${TGRSIM_UNITY} UNITY_BUILD_BATCH_SIZE 6)
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

tgrsim_add_test(common_test
  SOURCES common/child_process_test.cc common/input_error_test.cc common/mapped_file_test.cc common/staged_folder_test.cc
    common/yaml_fields_test.cc
  LIBS tgrsim::common tgrsim::yaml)

find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d ccalib)
tgrsim_add_test(camera_model_test
  SOURCES
    camera_model/camera_intrinsics_test.cc
    camera_model/camera_model_test.cc
    camera_model/cube_map_test.cc
  LIBS tgrsim::camera_model opencv_core opencv_calib3d opencv_ccalib)

tgrsim_add_test(head_control_test
  SOURCES head_control/head_geometry_test.cc head_control/controllers_test.cc head_control/command_controller_test.cc
    common/line_process_test.cc
  LIBS tgrsim::head_control tgrsim::common nlohmann_json::nlohmann_json)

tgrsim_add_test(dataset_test
  SOURCES
    dataset/feature_detections_test.cc
    dataset/mot_file_test.cc
    dataset/npy_file_test.cc
    dataset/seqinfo_test.cc
    dataset/trackeval_layout_test.cc
  LIBS tgrsim::dataset)

tgrsim_add_test(assignment_test
  SOURCES assignment/linear_assignment_test.cc
  LIBS tgrsim::assignment nlohmann_json::nlohmann_json)

tgrsim_add_test(metrics_test
  SOURCES
    metrics/box_iou_test.cc
    metrics/clear_test.cc
    metrics/detection_ap_test.cc
    metrics/eval_sequence_test.cc
    metrics/evaluator_test.cc
    metrics/hota_test.cc
    metrics/id_events_test.cc
    metrics/identity_test.cc
    metrics/numpy_sum_test.cc
    metrics/reid_metrics_test.cc
    metrics/report_test.cc
    metrics/tgr_hota_test.cc
    metrics/test_sequences.cc
  LIBS tgrsim::metrics)

tgrsim_add_test(apps_test
  SOURCES apps/eval_command_test.cc apps/lean_programs_test.cc apps/scene_command_test.cc
  LIBS tgrsim::dataset nlohmann_json::nlohmann_json)
target_compile_definitions(apps_test PRIVATE TGRSIM_BINARY="$<TARGET_FILE:tgrsim>" TGRSIM_VERSION="${PROJECT_VERSION}")
add_dependencies(apps_test tgrsim)

tgrsim_add_test(sim_test
  SOURCES
    sim/atlas_remap_test.cc
    sim/frames_test.cc
    sim/gait_test.cc
    sim/hall_test.cc
    sim/head_motion_test.cc
    sim/keyframes_test.cc
    sim/mujoco_guard_test.cc
    sim/mujoco_model_test.cc
    sim/person_test.cc
    sim/robot_test.cc
    sim/script_test.cc
    sim/social_force_test.cc
    sim/tour_test.cc
  LIBS tgrsim::sim opencv_imgproc)

# Whole tours: minutes under the sanitizers, so the asan preset leaves out the label `slow` (the
# code they run is covered there by the shorter tests) and does not build the two executables that
# hold only such tests.
if(NOT TGRSIM_SANITIZE)
  tgrsim_add_test(sim_world_test
    SOURCES sim/world_test.cc
    LIBS tgrsim::sim
    LABEL slow)
endif()

tgrsim_add_test(tracker_test
  SOURCES
    tracker/appearance_test.cc
    tracker/byte_tracker_test.cc
    tracker/oc_sort_tracker_test.cc
    tracker/bot_sort_tracker_test.cc
    tracker/deep_sort_tracker_test.cc
    tracker/hog_detector_test.cc
    tracker/kalman_filter_test.cc
    tracker/learned_detector_test.cc
    tracker/onnx_embedder_test.cc
    tracker/pairing_test.cc
    tracker/sequence_tracking_test.cc
    tracker/simulated_detector_test.cc
  LIBS tgrsim::tracker opencv_imgproc opencv_imgcodecs)

# The harness and the two libraries built on it (datasets, the paper's experiment), in one executable.
tgrsim_add_test(harness_test
  SOURCES
    harness/criteria_test.cc
    harness/h264_writer_test.cc
    harness/head_figures_test.cc
    harness/run_stages_test.cc
    harness/scenario_test.cc
    harness/scene_export_test.cc
    harness/scripted_events_test.cc
    harness/sequence_files_test.cc
    harness/tracking_config_test.cc
    dataset_builder/dataset_check_test.cc
    dataset_builder/dataset_plan_test.cc
    experiment/experiment_test.cc
  LIBS tgrsim::experiment tgrsim::dataset_builder tgrsim::harness)
target_compile_definitions(harness_test PRIVATE TGRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

tgrsim_add_test(search_test
  SOURCES search/evaluation_test.cc search/report_test.cc search/sampler_test.cc search/shrink_test.cc search/space_test.cc
  LIBS tgrsim::search)
target_compile_definitions(search_test PRIVATE TGRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `tgrsim search` end to end on a tiny space (label search: release only): bad input refused, a
# search's failures replayed by `tgrsim run`, shards merged round by round equal to one process.
add_test(NAME search.tiny_crossing
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/search/search_cli_test.sh" "$<TARGET_FILE:tgrsim>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_BINARY_DIR}/search-tests/tiny_crossing")
set_tests_properties(search.tiny_crossing PROPERTIES LABELS search TIMEOUT 900 COST 120)
# The samplers compared on a shipped space (docs/search.md): cross_entropy must find at least twice
# as many distinct failures as random at the same budget, over 6 seeds (labels search and full: about
# 70 minutes, left out of the default run). It fails today (1.88x): issue 26's target is open.
add_test(NAME search.samplers_compared
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/search/samplers_compared_test.sh" "$<TARGET_FILE:tgrsim>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_BINARY_DIR}/search-tests/samplers_compared")
set_tests_properties(search.samplers_compared PROPERTIES LABELS "search;full" TIMEOUT 10800)

if(NOT TGRSIM_SANITIZE)
  tgrsim_add_test(harness_render_test
    SOURCES harness/generate_test.cc dataset_builder/reid_data_test.cc dataset_builder/det_data_test.cc
    LIBS tgrsim::dataset_builder tgrsim::harness nlohmann_json::nlohmann_json
    LABEL slow)
endif()

tgrsim_add_test(sim_render_test
  SOURCES sim/fisheye_renderer_test.cc sim/ground_truth_test.cc sim/offscreen_read_test.cc sim/plane_blocks_test.cc
    sim/segment_draw_test.cc
  LIBS tgrsim::sim opencv_imgcodecs opencv_imgproc
  LABEL render)
target_compile_definitions(sim_render_test PRIVATE
  TGRSIM_RENDER_OUTPUT_DIR="${CMAKE_BINARY_DIR}/render_out" TGRSIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

tgrsim_add_test(apps_render_test
  SOURCES apps/det_command_test.cc apps/generate_command_test.cc apps/render_command_test.cc apps/reid_command_test.cc apps/run_command_test.cc
    apps/track_command_test.cc
  LIBS tgrsim::common tgrsim::dataset nlohmann_json::nlohmann_json opencv_imgcodecs
  LABEL render)
target_compile_definitions(apps_render_test PRIVATE
  TGRSIM_BINARY="$<TARGET_FILE:tgrsim>" TGRSIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  TGRSIM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(apps_render_test tgrsim)

# COST (seconds, as measured) lets ctest start the long tests first on a fresh clone, which has no
# timing history: the paper's experiment, started last, used to run alone for its last minute.
# The scenario suite: every scenarios/*.yaml is a ctest test that runs `tgrsim run` (exit 0 when
# every pass criterion holds), labelled `scenario`; files with `long: true` are labelled `full`
# too (left out of the default run). `timeout_s:` in the file sets the test's timeout.
file(GLOB TGRSIM_SCENARIO_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml")
foreach(scenario_file ${TGRSIM_SCENARIO_FILES})
  get_filename_component(scenario_name "${scenario_file}" NAME_WE)
  file(READ "${scenario_file}" scenario_text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${scenario_file}")  # labels follow edits
  set(scenario_labels scenario)
  if(scenario_text MATCHES "(^|\n)long: *true")
    list(APPEND scenario_labels full)
  endif()
  set(scenario_timeout 900)
  if(scenario_text MATCHES "(^|\n)timeout_s: *([0-9]+)")
    set(scenario_timeout "${CMAKE_MATCH_2}")
  endif()
  add_test(NAME "scenario.${scenario_name}"
    COMMAND tgrsim run "${scenario_file}" --out "${CMAKE_BINARY_DIR}/scenario-reports/${scenario_name}")
  set_tests_properties("scenario.${scenario_name}" PROPERTIES LABELS "${scenario_labels}" TIMEOUT "${scenario_timeout}" COST 50)
  # `weakened: "FLAGS"`: the scenario must catch that weakened tracker (tgrsim run exits 1 with those
  # flags); labels `scenario` and `weakened` (in the default release run: about 70 s at -j2, most
  # weakened trackers need no colour images)
  if(scenario_text MATCHES "(^|\n)weakened: *\"([^\"]*)\"")
    separate_arguments(weakened_flags UNIX_COMMAND "${CMAKE_MATCH_2}")
    add_test(NAME "scenario_weakened.${scenario_name}"
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/harness/expect_exit.sh" 1 "$<TARGET_FILE:tgrsim>" run "${scenario_file}"
              --out "${CMAKE_BINARY_DIR}/scenario-reports/weakened-${scenario_name}" --no-video ${weakened_flags})
    set_tests_properties("scenario_weakened.${scenario_name}" PROPERTIES LABELS "scenario;weakened" TIMEOUT "${scenario_timeout}")
  endif()
endforeach()

# Scenarios whose scripted event cannot happen (tests/harness/premises/): `tgrsim run` must end
# NOT REALISED (exit 4) with no criterion passed, never PASS or FAIL.
file(GLOB TGRSIM_PREMISE_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/harness/premises/*.yaml")
foreach(premise_file ${TGRSIM_PREMISE_FILES})
  get_filename_component(premise_name "${premise_file}" NAME_WE)
  add_test(NAME "scenario_premise.${premise_name}"
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/harness/expect_exit.sh" 4 "$<TARGET_FILE:tgrsim>" run "${premise_file}"
            --out "${CMAKE_BINARY_DIR}/scenario-reports/premise-${premise_name}" --no-video)
  set_tests_properties("scenario_premise.${premise_name}" PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()

# The paper's experiment at its ci scale: every variant of Tables II-V and Fig. 4 on a tiny synthetic
# TGRDB test split; passes when the orderings checked at that scale hold and the cache keeps its
# promises (reuse, rerun of one variant, resume after SIGKILL; label experiment).
add_test(NAME experiment.paper_ci
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/experiment/paper_ci_test.sh" "$<TARGET_FILE:tgrsim>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_BINARY_DIR}/experiment-reports/paper_ci")
set_tests_properties(experiment.paper_ci PROPERTIES LABELS experiment TIMEOUT 1500 COST 250)

# Faults on purpose (label faults, release and sanitizer builds): each writing command killed with
# SIGKILL at 20 seeded moments (nothing incomplete under a final name; the next run completes,
# equal to an uninterrupted run, and cleans what the killed ones left), writes that fail (ulimit -f,
# a read-only folder, a path through a file) and external trackers that hang, write gigabytes or
# print garbage (tests/faults/).
# Under the sanitizers each run is 5-10x slower: 10 kills per command there (every run still starts
# by cleaning the killed one's leftovers, and one run after them completes), 20 in release.
set(kill_count 20)
if(TGRSIM_SANITIZE)
  set(kill_count 10)
endif()
foreach(kill_command generate run dataset reid-data)
  string(REPLACE "-" "_" kill_test_name "${kill_command}")
  add_test(NAME "faults.kill_${kill_test_name}"
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/faults/kill_test.sh" "${kill_command}" "$<TARGET_FILE:tgrsim>"
            "${CMAKE_BINARY_DIR}/fault-tests/kill_${kill_test_name}" "${CMAKE_CURRENT_SOURCE_DIR}/faults/tiny.yaml" 16 ${kill_count})
  set_tests_properties("faults.kill_${kill_test_name}" PROPERTIES LABELS faults TIMEOUT 900 COST 40)
endforeach()
add_test(NAME faults.write_failures
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/faults/write_failure_test.sh" "$<TARGET_FILE:tgrsim>"
          "${CMAKE_BINARY_DIR}/fault-tests/write_failures" "${CMAKE_CURRENT_SOURCE_DIR}/faults/tiny.yaml")
set_tests_properties(faults.write_failures PROPERTIES LABELS faults TIMEOUT 600)

# submit.sh's and dataset's refusals of bad input (no cluster needed).
add_test(NAME slurm.submit_bad_input
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/submit_input_test.sh" "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:tgrsim>")
set_tests_properties(slurm.submit_bad_input PROPERTIES LABELS unit TIMEOUT 120)

# A sharded dataset through Slurm on a one-node cluster started from Debian's packages: equal to the
# one-process dataset, and a cancelled shard named by `dataset --check` and rerun (label slurm; needs
# root, as the daemons run as root in a private configuration).
add_test(NAME slurm.dataset_on_cluster
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/dataset_on_cluster_test.sh" "$<TARGET_FILE:tgrsim>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_BINARY_DIR}/slurm-test")
set_tests_properties(slurm.dataset_on_cluster PROPERTIES LABELS slurm TIMEOUT 1200 COST 70)

# A search through Slurm on the one-node cluster: two shards per round, one array and one merge
# per round, equal to the one-process search (label slurm).
add_test(NAME slurm.search_on_cluster
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/search_on_cluster_test.sh" "$<TARGET_FILE:tgrsim>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_BINARY_DIR}/slurm-search-test")
set_tests_properties(slurm.search_on_cluster PROPERTIES LABELS slurm TIMEOUT 1200 COST 60)

# reid/train.py on a tiny crop set, exported and checked in OpenCV (label slow: release only).
add_test(NAME reid.train_smoke
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/reid/train_smoke_test.sh" "$<TARGET_FILE:tgrsim>" "$<TARGET_FILE:tracker_test>"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(reid.train_smoke PROPERTIES LABELS slow TIMEOUT 600)

# detector/train.py on a tiny det-data set: five steps, export, OpenCV DNN against PyTorch on the
# fixture frames (label slow: release only); and its refusals of bad input (pure Python).
add_test(NAME detector.train_smoke
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/detector/train_smoke_test.sh" "$<TARGET_FILE:tgrsim>" "$<TARGET_FILE:tracker_test>"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(detector.train_smoke PROPERTIES LABELS slow TIMEOUT 600)
add_test(NAME detector.train_bad_input COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/detector/train_bad_input_test.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(detector.train_bad_input PROPERTIES LABELS slow TIMEOUT 300)

# The Python module's tests (tests/python, pytest from Debian's python3-pytest): the module from the
# build tree, compared with this build's `tgrsim`. In the release build only: an ASan-built module
# would need the sanitizer runtime preloaded into the interpreter (docs/python.md).
if(TGRSIM_BUILD_PYTHON AND NOT TGRSIM_SANITIZE)
  add_test(NAME python.pytest
    COMMAND ${TGRSIM_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider "${PROJECT_SOURCE_DIR}/tests/python"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 600 COST 60
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:tgrsim_python>;TGRSIM_BIN=$<TARGET_FILE_DIR:tgrsim>;PYTHONDONTWRITEBYTECODE=1")
endif()
