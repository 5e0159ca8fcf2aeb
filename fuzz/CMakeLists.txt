# libFuzzer targets (clang only). Each feeds its input to one of flotsam's readers; an InputError
# is the expected answer to bad bytes, and anything else (another exception, a crash, a sanitizer
# report, a hang) is a finding. The top-level CMakeLists.txt instruments every target with
# ASan, UBSan and libFuzzer's coverage when FLOTSAM_FUZZ is on; these link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLOTSAM_FUZZ needs clang's libFuzzer: "
                      "CC=clang CXX=clang++ cmake -S . -B build-fuzz -DFLOTSAM_FUZZ=ON")
endif()

foreach(target scene_fuzz mesh_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE flotsam_lib)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(${target} PRIVATE FLOTSAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
