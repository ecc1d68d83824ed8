# How every message quotes text it did not write (printable.hpp): the
# bottom of the tree, below the FORTRAN runtime, whose messages quote card
# text with it.
add_library(solwave_quoting printable.cpp)
target_include_directories(solwave_quoting PUBLIC ${PROJECT_SOURCE_DIR}/port)
target_link_libraries(solwave_quoting PRIVATE fmt::fmt)
