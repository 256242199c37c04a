# Compiler warnings and sanitizers shared by every tgrsim target.
add_library(tgrsim_options INTERFACE)
add_library(tgrsim::options ALIAS tgrsim_options)

target_compile_options(tgrsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough)
if(TGRSIM_WARNINGS_AS_ERRORS)
  target_compile_options(tgrsim_options INTERFACE -Werror)
endif()
if(TGRSIM_SANITIZE)
  # -O1, as the sanitizers' authors advise: at -O0 Eigen's expression templates and the renderer's
  # per-pixel loops ran 20-30x slower than the release build (the asan suite's time went to them)
  target_compile_options(tgrsim_options INTERFACE -O1
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tgrsim_options INTERFACE -fsanitize=address,undefined)
endif()
if(TGRSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TGRSIM_FUZZ needs clang (libFuzzer): configure with the preset fuzz")
  endif()
  target_compile_options(tgrsim_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tgrsim_options INTERFACE -fsanitize=address,undefined)
endif()

# ccache when present (scripts/setup.sh installs Debian's), its cache in the user's home (outside
# the clone, so that a later build on the same machine reuses it). The sloppiness lets it cache
# compiles that use a precompiled header (tgrsim_precompile below); paths are hashed relative to the
# source folder and without the build folder (one clone's presets with equal flags, or a fresh clone
# in the same place, hit the same entries). CI's time target is for a cold cache: nothing may depend on it.
find_program(TGRSIM_CCACHE ccache)
if(TGRSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" CCACHE_NOHASHDIR=true ${TGRSIM_CCACHE})
endif()

# tgrsim_precompile(TARGET HEADER...) precompiles the heavy third-party headers a target's sources
# include, with TGRSIM_PCH=ON. Off by default: measured on GCC 12 with -g, a header of CLI11, Eigen,
# OpenCV, MuJoCo and GoogleTest precompiles into ~190 MB that takes 8-18 s to build and slows small
# sources down (loading it costs more than parsing GoogleTest), so a clean build was no faster
# (docs/building.md). The sources never rely on it: each includes what it uses.
option(TGRSIM_PCH "Precompile the heavy third-party headers (measured: no gain, docs/building.md)" OFF)
# Unity batches for the test executables and the three programs (the measured gain: docs/building.md).
option(TGRSIM_UNITY "Build the test executables and the programs as unity batches" ON)
function(tgrsim_precompile target)
  if(TGRSIM_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
# tgrsim_precompile_reuse(TARGET FROM) compiles TARGET with FROM's precompiled header (same flags;
# -Winvalid-pch with -Werror fails the build if GCC finds it does not fit). A precompiled header
# costs 8-18 s to build and saves 0.2-3 s per source, so it can pay only when many sources share it.
function(tgrsim_precompile_reuse target from)
  if(TGRSIM_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
