include(GoogleTest)

# Tests that need a tool the machine may lack (the gfortran and f2c
# references, valgrind) skip without it, so that a developer without them
# still runs the rest. CI must not end green because an install step
# failed: there (CI=true in the environment) the option is on, and a
# missing tool stops the configuration instead.
if("$ENV{CI}" STREQUAL "true")
  set(solwave_in_ci ON)
else()
  set(solwave_in_ci OFF)
endif()
option(SOLWAVE_REQUIRE_REFERENCES
  "fail the configuration where a test would skip for a missing tool" ${solwave_in_ci})

# add_solwave_test(NAME SOURCES... LIBS ... [SLOW FILTER]): one GoogleTest
# executable. SLOW labels "slow" the tests that match FILTER (a gtest filter:
# patterns separated by ':', "*" for all), so that `ctest -LE slow`, the
# edit-build-test loop, leaves them out (docs/testing.md); CI runs them all.
function(add_solwave_test name)
  cmake_parse_arguments(T "" "SLOW" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  # SOLWAVE_REQUIRE_REFERENCES: support/missing_tool.hpp fails, rather
  # than skips, a test whose tool is missing at test time.
  if(SOLWAVE_REQUIRE_REFERENCES)
    set(require 1)
  else()
    set(require 0)
  endif()
  target_compile_definitions(${name} PRIVATE
    SOLWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SOLWAVE_REQUIRE_REFERENCES=${require})
  # tests/support/files.hpp and the other headers shared between folders.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(NOT T_SLOW)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  else()
    if(NOT T_SLOW STREQUAL "*")
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${T_SLOW}"
        TEST_LIST ${name}_FAST)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_SLOW}"
      TEST_LIST ${name}_SLOW PROPERTIES LABELS slow)
  endif()
endfunction()

add_subdirectory(program)
add_subdirectory(quoting)
add_subdirectory(command_io)
add_subdirectory(fortran_io)

# Shared by the tests of the command: a command line through the shell.
add_library(solwave_test_command STATIC support/command.cpp)
target_include_directories(solwave_test_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_test_command PUBLIC GTest::gtest)

# Shared by the golden and cross-check tests: engines in-process, programs
# as child processes, and the generator of random decks.
add_library(solwave_test_support STATIC
  support/engines.cpp support/compare.cpp support/deck_generator.cpp)
target_include_directories(solwave_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_test_support PUBLIC solwave_literal solwave_deck fmt::fmt
  solwave_test_command)

add_solwave_test(golden_test SOURCES golden/golden_test.cpp LIBS solwave_test_support)

# The reference builds of legacy/solwave.f, when gfortran and f2c are here.
find_program(GFORTRAN_PROGRAM gfortran)
find_program(F2C_PROGRAM f2c)
find_library(F2C_LIBRARY f2c)
set(SOLWAVE_REFERENCE_DIR ${PROJECT_BINARY_DIR}/legacy)
if(GFORTRAN_PROGRAM AND F2C_PROGRAM AND F2C_LIBRARY)
  set(reference_programs "")
  foreach(ref gfortran f2c gfortran-bz f2c-bz)
    list(APPEND reference_programs ${SOLWAVE_REFERENCE_DIR}/solwave-${ref})
  endforeach()
  add_custom_command(
    OUTPUT ${reference_programs}
    COMMAND ${PROJECT_SOURCE_DIR}/legacy/build.sh ${SOLWAVE_REFERENCE_DIR}
            gfortran f2c gfortran-bz f2c-bz
    DEPENDS ${PROJECT_SOURCE_DIR}/legacy/solwave.f ${PROJECT_SOURCE_DIR}/legacy/build.sh
    COMMENT "Building the gfortran and f2c references from legacy/solwave.f")
  add_custom_target(legacy_references ALL DEPENDS ${reference_programs})
elseif(SOLWAVE_REQUIRE_REFERENCES)
  message(FATAL_ERROR "gfortran, f2c or libf2c is missing, and SOLWAVE_REQUIRE_REFERENCES "
    "forbids the tests that need them to skip: apt-get install gfortran f2c libf2c2-dev")
else()
  message(STATUS "gfortran or f2c missing: the cross-check will skip")
endif()
# valgrind runs the memcheck tests of tests/robustness; they skip without it.
find_program(VALGRIND_PROGRAM valgrind)
if(NOT VALGRIND_PROGRAM AND SOLWAVE_REQUIRE_REFERENCES)
  message(FATAL_ERROR "valgrind is missing, and SOLWAVE_REQUIRE_REFERENCES forbids the "
    "memcheck tests to skip: apt-get install valgrind")
endif()

add_solwave_test(crosscheck_test
  SOURCES crosscheck/crosscheck_test.cpp
  LIBS solwave_test_support)
target_compile_definitions(crosscheck_test PRIVATE
  SOLWAVE_REFERENCE_DIR="${SOLWAVE_REFERENCE_DIR}")

# Regenerates golden/ from the references (never run by the tests).
add_custom_target(golden COMMAND ${PROJECT_SOURCE_DIR}/golden/regenerate.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL)

add_solwave_test(cli_test SOURCES cli/cli_test.cpp LIBS solwave_test_support)
add_dependencies(cli_test solwave)
target_compile_definitions(cli_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>"
  SOLWAVE_VERSION="${PROJECT_VERSION}")

# The printout to a file, a pipe, a full disk, and cut by a signal.
add_solwave_test(cli_print_sinks_test SOURCES cli/print_sinks_test.cpp LIBS solwave_test_support)
add_dependencies(cli_print_sinks_test solwave)
target_compile_definitions(cli_print_sinks_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>"
  SOLWAVE_REFERENCE_DIR="${SOLWAVE_REFERENCE_DIR}")
if(TARGET legacy_references)
  add_dependencies(cli_print_sinks_test legacy_references)
endif()

add_subdirectory(core)
add_subdirectory(deck)
add_subdirectory(printout)
add_subdirectory(tools)
add_subdirectory(robustness)
add_subdirectory(analysis)
add_subdirectory(install)
add_subdirectory(cards)
add_subdirectory(arith)
add_subdirectory(figures)
add_subdirectory(browser)
