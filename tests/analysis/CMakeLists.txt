# Tests of the figures and the wave measurements (port/analysis/) and of
# the plot and analyze commands.
find_package(LibXml2 REQUIRED)

add_solwave_test(analysis_wave_finder_test SOURCES wave_finder_test.cpp LIBS solwave_analysis)
add_solwave_test(analysis_wave_finder_linear_test SOURCES wave_finder_linear_test.cpp LIBS solwave_analysis)
add_solwave_test(analysis_timeline_test SOURCES timeline_test.cpp LIBS solwave_analysis)
add_solwave_test(analysis_svg_test SOURCES svg_test.cpp LIBS solwave_analysis LibXml2::LibXml2)
add_solwave_test(analysis_report_test SOURCES report_test.cpp LIBS solwave_analysis)

# The commands, and the checked-in docs/figures/, through the binary.
add_solwave_test(analysis_commands_test SOURCES commands_test.cpp LIBS solwave_analysis solwave_test_command)
add_dependencies(analysis_commands_test solwave)
target_compile_definitions(analysis_commands_test PRIVATE
  SOLWAVE_BINARY="$<TARGET_FILE:solwave>")

# Remakes docs/figures/ with this build (never run by the tests):
#   cmake --build build/default --target figures
add_custom_target(figures
  COMMAND ${PROJECT_SOURCE_DIR}/docs/figures/regenerate.sh $<TARGET_FILE:solwave>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL)
add_dependencies(figures solwave)

# Other decks than the report's, through the library and the binary.
add_solwave_test(analysis_any_deck_test SOURCES any_deck_test.cpp LIBS solwave_analysis solwave_test_command)
add_dependencies(analysis_any_deck_test solwave)
target_compile_definitions(analysis_any_deck_test PRIVATE
  SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
