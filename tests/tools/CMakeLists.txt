# Tests of the tools for card decks and printouts: check, punch, diff and
# card-image decks.
add_solwave_test(tools_card_image_test SOURCES card_image_test.cpp LIBS solwave_deck)
add_solwave_test(tools_check_test SOURCES check_test.cpp LIBS solwave_tools)
add_solwave_test(tools_punch_test SOURCES punch_test.cpp LIBS solwave_tools solwave_test_support)
target_compile_definitions(tools_punch_test PRIVATE
  SOLWAVE_REFERENCE_DIR="${SOLWAVE_REFERENCE_DIR}")
if(TARGET legacy_references)
  add_dependencies(tools_punch_test legacy_references)
endif()
add_solwave_test(tools_diff_test SOURCES diff_test.cpp LIBS solwave_tools solwave_test_command)
add_dependencies(tools_diff_test solwave)
target_compile_definitions(tools_diff_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
add_solwave_test(tools_cli_test SOURCES tools_cli_test.cpp LIBS solwave_test_command)
add_dependencies(tools_cli_test solwave)
target_compile_definitions(tools_cli_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
# Every command on every input of the fuzz corpora: status 0 to 2, no signal.
add_solwave_test(tools_every_command_test SOURCES every_command_test.cpp LIBS solwave_test_command)
add_dependencies(tools_every_command_test solwave)
target_compile_definitions(tools_every_command_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
