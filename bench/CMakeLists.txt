# Benchmarks (docs/performance.md). Built by the default build when
# Google Benchmark is installed (libbenchmark-dev); no test depends on them
# and none is timed by ctest.
#   bench_micro               Fw.d editing and one time step (Google Benchmark)
#   bench_large_string        the core on N = 10^6 (no deck can punch it)
#   bench_stream_copy         the memory bandwidth bound for the above
#   bench_exhaustive_f_edit   all 2^32 floats, exact path against general
# bench/compare runs them and times solwave against gfortran -O2.
# Without Google Benchmark the default build leaves bench/ out; the tools
# that need no library can still be built by name (bench/compare does).
find_package(Threads REQUIRED)
if(benchmark_FOUND)
  set(bench_all "")
  add_executable(bench_micro micro_benchmarks.cpp)
  target_link_libraries(bench_micro PRIVATE solwave_core solwave_fio benchmark::benchmark)
else()
  set(bench_all EXCLUDE_FROM_ALL)
endif()

add_executable(bench_large_string ${bench_all} large_string.cpp)
target_link_libraries(bench_large_string PRIVATE solwave_deck)

add_executable(bench_stream_copy ${bench_all} stream_copy.cpp)
target_link_libraries(bench_stream_copy PRIVATE Threads::Threads)

# Built always: ctest -L exhaustive runs it (tests/fortran_io/CMakeLists.txt).
add_executable(bench_exhaustive_f_edit exhaustive_f_edit.cpp)
target_link_libraries(bench_exhaustive_f_edit PRIVATE solwave_fio Threads::Threads)
