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

# The line-for-line translation of legacy/solwave.f: the reference engine.
add_library(solwave_literal literal/solwave_literal.cpp)
target_link_libraries(solwave_literal PUBLIC solwave_fio)

# ---------------------------------------------------------------------------
# The modern simulation core (port/core/): state, tension laws, stepper and
# observers, with the deck front end run_deck() that the command calls.
add_library(solwave_core
  core/csv_table.cpp
  core/deck_cards.cpp
  core/energy.cpp
  core/printout.cpp
  core/progress.cpp
  core/run_deck.cpp
  core/simulate.cpp
)
target_include_directories(solwave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_core PUBLIC solwave_fio)
# The per-particle loops marked omp simd are vectorised and no others
# (core/loops.hpp says which and why): SSE2 sqrt, add, multiply and divide
# are correctly rounded lane by lane and nothing is reassociated (no
# fast-math), so each lane does the program's operations in its order.
# -fopenmp-simd only reads the simd pragmas: no OpenMP runtime. PUBLIC, as
# the loops are in headers. No errno from sqrt, as in FORTRAN, so that
# sqrt needs no branch and its loop can be vectorised.
target_compile_options(solwave_core PUBLIC -fopenmp-simd)
target_compile_options(solwave_core PRIVATE -fno-tree-vectorize -fno-math-errno)
