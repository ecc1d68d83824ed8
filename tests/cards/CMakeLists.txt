# Tests of the card media (port/cards/): the code tables, every medium and
# keypunch table on every deck of decks/ and on the deck fuzzer's decks,
# auto-detection, each bad-media message, the picture, and the commands.
find_package(LibXml2 REQUIRED)

add_solwave_test(cards_codes_test SOURCES codes_test.cpp LIBS solwave_cards)
add_solwave_test(cards_media_test
  SOURCES media_test.cpp
  LIBS solwave_cards solwave_test_support)
add_solwave_test(cards_picture_test SOURCES picture_test.cpp LIBS solwave_tools LibXml2::LibXml2)
add_solwave_test(cards_cli_test SOURCES cli_test.cpp LIBS solwave_cards solwave_test_command)
add_dependencies(cards_cli_test solwave)
target_compile_definitions(cards_cli_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
# A card after the STOP that cannot be decoded, through every command and
# medium; the bounds of cards show.
add_solwave_test(cards_unread_test SOURCES unread_cards_test.cpp LIBS solwave_test_command)
add_dependencies(cards_unread_test solwave)
target_compile_definitions(cards_unread_test PRIVATE SOLWAVE_BINARY="$<TARGET_FILE:solwave>")
