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
