cmake_minimum_required(VERSION 3.25)
project(solwave VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# compile_commands.json in the build directory, for editors and clangd,
# unless turned off (-DCMAKE_EXPORT_COMPILE_COMMANDS=OFF).
if("${CMAKE_EXPORT_COMPILE_COMMANDS}" STREQUAL "")
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

# Bit-for-bit: REAL arithmetic must be IEEE single precision in the
# FORTRAN's order on every x86-64, so no contraction into FMA and no
# fast-math; no -march=native either.
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)

# Where the build puts solwave's loadable modules (the PNG and PDF renderer,
# port/CMakeLists.txt); the tests built here find them on their run path.
# The command itself, which is installed, has a run path relative to itself
# that serves the build tree and the installed tree alike
# (packaging/CMakeLists.txt).
set(SOLWAVE_MODULE_DIR ${PROJECT_BINARY_DIR}/lib/solwave)
set(CMAKE_BUILD_RPATH ${SOLWAVE_MODULE_DIR})

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(port)
# The command comes last: it links every engine the libraries above define.
add_subdirectory(port/cli)
# Install rules, man pages, completion and the Debian package.
add_subdirectory(packaging)

# Benchmarks (bench/): built with everything when Google Benchmark is
# installed; without it only on demand (bench/compare asks for the tools it
# runs). Nothing else depends on them, so the sanitize preset, whose build
# is for the tests, leaves them out (SOLWAVE_BENCH=OFF).
option(SOLWAVE_BENCH "add the benchmarks of bench/ to the build" ON)
if(SOLWAVE_BENCH)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark missing (libbenchmark-dev): bench/ is built only on demand")
  endif()
  add_subdirectory(bench)
endif()

# Fuzz targets (fuzz/): a library the robustness tests use; with
# SOLWAVE_FUZZ (the "fuzz" preset, clang++) also the libFuzzer executables.
option(SOLWAVE_FUZZ "build the libFuzzer executables of fuzz/ (clang++)" OFF)
add_subdirectory(fuzz)

# The workflow presets' test step builds the target "test", which runs
# ctest with these arguments: as many tests at once as the machine has
# cores. (CMake 3.25's ctest runs one at a time unless told a number, and a
# preset can only name a fixed one.)
cmake_host_system_information(RESULT solwave_cores QUERY NUMBER_OF_LOGICAL_CORES)
set(SOLWAVE_TEST_TIMEOUT "" CACHE STRING
  "seconds each test may take in the target test (empty: ctest's default)")
# The exhaustive checks (ctest -L exhaustive, an hour of CPU) are left out.
set(CMAKE_CTEST_ARGUMENTS --parallel ${solwave_cores} --output-on-failure --no-tests=error
  --label-exclude exhaustive)
if(SOLWAVE_TEST_TIMEOUT)
  list(APPEND CMAKE_CTEST_ARGUMENTS --timeout ${SOLWAVE_TEST_TIMEOUT})
endif()
include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
