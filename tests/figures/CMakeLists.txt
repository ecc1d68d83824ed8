# Figures as PNG and PDF (port/analysis/figure_output), tested by their
# pixels; the HTML animation's page (port/analysis/animation) and the
# animate command; docs/animations/ kept up to date.
add_executable(figure_convert figure_convert.cpp)
target_link_libraries(figure_convert PRIVATE solwave_figures)

# The PDF is rendered back by poppler's pdftoppm and compared with the PNG.
find_program(PDFTOPPM_PROGRAM pdftoppm)
if(NOT PDFTOPPM_PROGRAM AND SOLWAVE_REQUIRE_REFERENCES)
  message(FATAL_ERROR "pdftoppm is missing, and SOLWAVE_REQUIRE_REFERENCES forbids the PDF "
    "tests to skip: apt-get install poppler-utils")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_CAIRO REQUIRED IMPORTED_TARGET cairo cairo-png)
add_solwave_test(figure_output_test SOURCES figure_output_test.cpp
  LIBS solwave_figures PkgConfig::TEST_CAIRO)
target_compile_definitions(figure_output_test PRIVATE
  PDFTOPPM_PROGRAM="${PDFTOPPM_PROGRAM}")

# plot --style report, judged by its pixels against the gfortran printout.
add_solwave_test(report_style_test SOURCES report_style_test.cpp
  LIBS solwave_figures solwave_analysis PkgConfig::TEST_CAIRO)
target_compile_definitions(report_style_test PRIVATE
  PDFTOPPM_PROGRAM="${PDFTOPPM_PROGRAM}")

# A long string's extremes in PNG and PDF.
add_solwave_test(long_string_test SOURCES long_string_test.cpp
  LIBS solwave_figures solwave_analysis PkgConfig::TEST_CAIRO)
target_compile_definitions(long_string_test PRIVATE
  PDFTOPPM_PROGRAM="${PDFTOPPM_PROGRAM}")

add_solwave_test(plot_style_command_test SOURCES plot_style_command_test.cpp LIBS solwave_test_command)
add_dependencies(plot_style_command_test solwave)
target_compile_definitions(plot_style_command_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")

add_solwave_test(animation_test SOURCES animation_test.cpp LIBS solwave_figures)

# The page's script, a file of its own (port/analysis/animation.js), is
# JavaScript that node parses; Browser.* run it.
find_program(NODE_PROGRAM NAMES node nodejs)
if(NODE_PROGRAM)
  add_test(NAME AnimationScript.NodeChecksIt
    COMMAND ${NODE_PROGRAM} --check ${PROJECT_SOURCE_DIR}/port/analysis/animation.js)
elseif(SOLWAVE_REQUIRE_REFERENCES)
  message(FATAL_ERROR "node is missing, and SOLWAVE_REQUIRE_REFERENCES forbids the script's "
    "check to skip: apt-get install nodejs")
else()
  message(STATUS "node missing: the animation script's syntax check will not run")
endif()

add_solwave_test(animate_command_test SOURCES animate_command_test.cpp LIBS solwave_test_command fmt::fmt)
add_dependencies(animate_command_test solwave)
target_compile_definitions(animate_command_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")

# docs/figures/ and docs/animations/ are what docs/figures/regenerate.sh
# makes with this build (remade into a scratch folder and compared).
add_test(NAME Figures.DocsAreUpToDate
  COMMAND ${PROJECT_SOURCE_DIR}/tests/figures/docs_are_current.sh $<TARGET_FILE:solwave>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Remakes docs/animations/fig06-preview.png (never run by the tests; needs
# chromium and apngasm):
#   cmake --build build/default --target animation-preview
add_custom_target(animation-preview
  COMMAND ${PROJECT_SOURCE_DIR}/docs/animations/preview.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL)
