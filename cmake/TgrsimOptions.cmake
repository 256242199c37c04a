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
# the clone, so that a later build on the same machine reuses it). Paths are hashed relative to the
# source folder and without the build folder (one clone's presets with equal flags, or a fresh clone
# in the same place, hit the same entries). CI's time target is for a cold cache: nothing may depend on it.
find_program(TGRSIM_CCACHE ccache)
if(TGRSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" CCACHE_NOHASHDIR=true ${TGRSIM_CCACHE})
endif()

# Unity batches for the test executables and the three programs (the measured gain, and why
# precompiled headers were measured and left out: docs/building.md).
option(TGRSIM_UNITY "Build the test executables and the programs as unity batches" ON)
