# Bad input, faults and fuzzing: clear errors, no crashes,
# nothing lost.
add_library(solwave_robust_support STATIC
  robust_support.cpp reference_check.cpp broken_decks.cpp)
target_link_libraries(solwave_robust_support PUBLIC solwave_test_support)
target_compile_definitions(solwave_robust_support PRIVATE
  SOLWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SOLWAVE_REFERENCE_DIR="${SOLWAVE_REFERENCE_DIR}")

# How gfortran reads fields from an external file (data/external_reads.tsv).
add_solwave_test(robustness_external_reads_test SOURCES external_reads_test.cpp LIBS solwave_fio)
# Each kind of bad card, both engines, exact messages.
add_solwave_test(robustness_bad_input_test SOURCES bad_input_test.cpp LIBS solwave_robust_support)
# Every deck cut at every card; one cut at every byte, against gfortran.
add_solwave_test(robustness_truncation_test SOURCES truncation_test.cpp
  LIBS solwave_robust_support SLOW *)
# Seeded broken decks against the gfortran build.
add_solwave_test(robustness_broken_crosscheck_test SOURCES broken_crosscheck_test.cpp
  LIBS solwave_robust_support SLOW *)
# The command: decks that are not files of cards, output that fails.
add_solwave_test(robustness_cli_faults_test SOURCES cli_faults_test.cpp
  LIBS solwave_robust_support)
add_dependencies(robustness_cli_faults_test solwave)
target_compile_definitions(robustness_cli_faults_test PRIVATE
  SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
# The command under valgrind's memcheck, where valgrind is installed.
find_program(VALGRIND_PROGRAM valgrind)
if(NOT VALGRIND_PROGRAM)
  set(VALGRIND_PROGRAM "")
  message(STATUS "valgrind missing: the memcheck tests will skip")
endif()
add_solwave_test(robustness_memcheck_test SOURCES memcheck_test.cpp LIBS solwave_test_command
  SLOW *)
add_dependencies(robustness_memcheck_test solwave)
target_compile_definitions(robustness_memcheck_test PRIVATE
  SOLWAVE_BINARY="$<TARGET_FILE:solwave>" SOLWAVE_VALGRIND="${VALGRIND_PROGRAM}")
if(TARGET legacy_references)
  foreach(test robustness_truncation_test robustness_broken_crosscheck_test)
    add_dependencies(${test} legacy_references)
  endforeach()
endif()
# The fuzz targets on every input kept under fuzz/regressions and fuzz/seeds.
add_solwave_test(robustness_fuzz_regressions_test SOURCES fuzz_regressions_test.cpp
  LIBS solwave_fuzz_targets solwave_test_support)
# run hardened: messages, out of memory, the output file, signals, slow and
# endless decks, blow-ups, cards after the STOP, --progress, --threads.
add_solwave_test(robustness_run_hardening_test SOURCES run_hardening_test.cpp
  LIBS solwave_robust_support SLOW OutOfMemory.*:RunOptions.ProgressOnAndOff)
add_dependencies(robustness_run_hardening_test solwave)
target_compile_definitions(robustness_run_hardening_test PRIVATE
  SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
if(TARGET legacy_references)
  add_dependencies(robustness_run_hardening_test legacy_references)
endif()
# Every command's files through the one output layer, and messages quoted
# once (output_layer_test.cpp).
add_solwave_test(robustness_output_layer_test SOURCES output_layer_test.cpp
  LIBS solwave_test_command)
add_dependencies(robustness_output_layer_test solwave)
target_compile_definitions(robustness_output_layer_test PRIVATE
  SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
