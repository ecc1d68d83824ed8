# Tests of the deck layer (port/deck/): the program's cards read and walked,
# run_deck, and the energy and progress lines.
add_solwave_test(deck_energy_test SOURCES energy_test.cpp LIBS solwave_deck)
add_solwave_test(deck_blowup_watch_test SOURCES blowup_watch_test.cpp LIBS solwave_deck)
add_solwave_test(deck_run_deck_test SOURCES run_deck_test.cpp LIBS solwave_deck)
add_solwave_test(deck_precision_test SOURCES precision_test.cpp LIBS solwave_deck)
add_solwave_test(deck_progress_test SOURCES progress_test.cpp LIBS solwave_deck)
