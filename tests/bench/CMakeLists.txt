# Speed tools (issue #6): built with the project, never run by ctest.
#  - yardstick_wcsph: the plain C WCSPH step that `flotsam bench` is measured against;
#  - flotsam_microbench: Google Benchmark micro-benchmarks of the kernels, the grid and the
#    rates (only when libbenchmark-dev is installed);
#  - record.py appends rows to results/<machine>.csv (see results/README.md).
find_package(OpenMP REQUIRED COMPONENTS C)

add_executable(yardstick_wcsph yardstick_wcsph.c)
target_compile_options(yardstick_wcsph PRIVATE -O3 -Wall -Wextra)
if(FLOTSAM_NATIVE)
  target_compile_options(yardstick_wcsph PRIVATE -march=native)
endif()
target_link_libraries(yardstick_wcsph PRIVATE OpenMP::OpenMP_C m)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(flotsam_microbench microbench.cpp)
  target_compile_options(flotsam_microbench PRIVATE -Wall -Wextra)
  target_link_libraries(flotsam_microbench PRIVATE flotsam_lib benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: flotsam_microbench is not built "
                 "(apt-get install libbenchmark-dev)")
endif()
