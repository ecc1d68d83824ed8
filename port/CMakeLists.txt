# The FORTRAN formatted-I/O runtime.
add_library(solwave_fio
  fortran_io/deck_error.cpp
  fortran_io/edit_output.cpp
  fortran_io/edit_input.cpp
  fortran_io/format.cpp
  fortran_io/printer.cpp
  fortran_io/card_reader.cpp
)
target_include_directories(solwave_fio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_fio PUBLIC fmt::fmt)
