# `solwave animate`'s page in a real browser: Debian's headless chromium,
# driven over the DevTools protocol by animation_test.py (Python's standard
# library only). Without chromium the tests skip (status 77) with a message;
# where SOLWAVE_REQUIRE_REFERENCES is on (CI) a missing chromium stops the
# configuration instead.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(CHROMIUM_PROGRAM NAMES chromium chromium-browser)
if(NOT CHROMIUM_PROGRAM)
  if(SOLWAVE_REQUIRE_REFERENCES)
    message(FATAL_ERROR "chromium is missing, and SOLWAVE_REQUIRE_REFERENCES forbids the "
      "browser tests to skip: apt-get install chromium")
  endif()
  message(STATUS "chromium missing: the browser tests will skip")
  set(CHROMIUM_PROGRAM "")
endif()

set(browser_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${browser_work})
foreach(page Figure6 Figure4Overlay LongRun DegenerateRanges)
  add_test(NAME Browser.${page}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/animation_test.py ${page})
  # Status 77 is a skip, but not where the tools are required.
  if(NOT SOLWAVE_REQUIRE_REFERENCES)
    set_tests_properties(Browser.${page} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  set_tests_properties(Browser.${page} PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "SOLWAVE=$<TARGET_FILE:solwave>;CHROMIUM=${CHROMIUM_PROGRAM};SOLWAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SOLWAVE_WORK_DIR=${browser_work}")
endforeach()
# The frame rate is measured: alone, not beside other tests.
set_tests_properties(Browser.LongRun PROPERTIES RUN_SERIAL TRUE)
# Over five seconds each: out of the quick loop (ctest -LE slow).
set_tests_properties(Browser.LongRun Browser.Figure6 PROPERTIES LABELS slow)
