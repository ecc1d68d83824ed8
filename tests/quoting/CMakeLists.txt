# The one way a message quotes text (port/quoting/).
add_solwave_test(quoting_printable_test SOURCES printable_test.cpp LIBS solwave_quoting)
