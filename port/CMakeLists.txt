# The 1972 program's facts (program/facts.hpp): its FORMAT texts, DIMENSION,
# the bound of the second velocity READ, the card's columns and FORMAT
# 2001's columns. Header-only; every library below sees it through fio.
add_library(solwave_program INTERFACE)
target_include_directories(solwave_program INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# How every message quotes text it did not write (port/quoting/).
add_subdirectory(quoting)

# The FORTRAN formatted-I/O runtime.
add_library(solwave_fio
  fortran_io/deck_error.cpp
  fortran_io/edit_output.cpp
  fortran_io/edit_input.cpp
  fortran_io/format.cpp
  fortran_io/printer.cpp
  fortran_io/fixed_record.cpp
  fortran_io/printer_writer.cpp
  fortran_io/card_reader.cpp
  fortran_io/carriage.cpp
)
target_include_directories(solwave_fio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Threads: the Printer's writer thread (fortran_io/printer_writer.hpp).
find_package(Threads REQUIRED)
target_link_libraries(solwave_fio PUBLIC solwave_program solwave_quoting fmt::fmt Threads::Threads)

# The command's input and output: files written, decks read, signals,
# messages (port/command_io/).
add_subdirectory(command_io)

# The line-for-line translation of legacy/solwave.f: the reference engine.
add_library(solwave_literal literal/solwave_literal.cpp)
target_link_libraries(solwave_literal PUBLIC solwave_fio solwave_arith)
# The observers' types it shows its state in (core/observer.hpp) come with
# the core's headers, whose loops are marked omp simd; none is instantiated
# here, and the flag only keeps GCC from warning of the pragma.
target_compile_options(solwave_literal PRIVATE -fopenmp-simd)

# ---------------------------------------------------------------------------
# Historical machines' floating point (port/arith/): the Univac 1108's and
# IBM System/360's REAL, exact operations cut to their digits. GMP's
# rationals convert decimals exactly (Debian libgmp-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmpxx gmp)
add_library(solwave_arith
  arith/arithmetic_model.cpp
  arith/decimal_conversion.cpp
  arith/exact_ops.cpp
  arith/exact_rational.cpp
  arith/float_format.cpp
)
target_include_directories(solwave_arith PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_arith PUBLIC PkgConfig::GMP fmt::fmt PRIVATE solwave_quoting)

# ---------------------------------------------------------------------------
# The modern simulation core (port/core/): state, tension laws, stepper,
# driver and observers; no cards, no printouts, no I/O.
add_library(solwave_core
  core/simulate.cpp
  core/worker_pool.cpp
)
target_include_directories(solwave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Threads: the stepper's WorkerPool for long strings (core/worker_pool.hpp).
find_package(Threads REQUIRED)
target_link_libraries(solwave_core PUBLIC solwave_arith Threads::Threads)
# The per-particle loops marked omp simd are vectorised and no others
# (core/loops.hpp says which and why): SSE2 sqrt, add, multiply and divide
# are correctly rounded lane by lane and nothing is reassociated (no
# fast-math), so each lane does the program's operations in its order.
# -fopenmp-simd only reads the simd pragmas: no OpenMP runtime. No errno
# from sqrt, as in FORTRAN, so that sqrt needs no branch and its loop can
# be vectorised. PUBLIC: the loops are templates in headers, and wherever
# they are compiled (a test's model, a benchmark) they must be compiled so.
target_compile_options(solwave_core PUBLIC -fopenmp-simd -fno-tree-vectorize -fno-math-errno)

# ---------------------------------------------------------------------------
# The deck layer (port/deck/): the 1972 program's cards read and walked,
# each run simulated by the core, and what it prints (the printout, a CSV
# table, the energy lines, progress). run_deck() is what `solwave run` calls.
add_library(solwave_deck
  deck/blowup_watch.cpp
  deck/csv_table.cpp
  deck/deck_cards.cpp
  deck/deck_walk.cpp
  deck/energy.cpp
  deck/printout.cpp
  deck/progress.cpp
  deck/run_deck.cpp
)
target_include_directories(solwave_deck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_deck PUBLIC solwave_core solwave_fio solwave_arith)

# ---------------------------------------------------------------------------
# Reading printouts back as data (port/printout/): for diff, plot, analyze.
add_library(solwave_printout
  printout/printed_field.cpp
  printout/printout_reader.cpp
  printout/printout_stream.cpp
)
target_include_directories(solwave_printout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_printout PUBLIC solwave_fio fmt::fmt)

# ---------------------------------------------------------------------------
# The report's figures drawn again and its waves measured (port/analysis/):
# for `solwave plot` and `solwave analyze`.
add_library(solwave_analysis
  analysis/animation_builder.cpp
  analysis/figures.cpp
  analysis/input_feed.cpp
  analysis/plot_request.cpp
  analysis/report.cpp
  analysis/series.cpp
  analysis/svg_plot.cpp
  analysis/timeline.cpp
  analysis/wave_finder.cpp
)
target_include_directories(solwave_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_analysis PUBLIC solwave_deck solwave_printout fmt::fmt)

# ---------------------------------------------------------------------------
# Tools for card decks and printouts (port/tools/): check, punch, diff, and
# the picture of a deck as punched cards (cards show).
# yaml-cpp reads punch's spec files (YAML, and JSON as YAML's subset) and
# keeps every scalar as its text, so a value is punched as the decimal given.
find_package(yaml-cpp REQUIRED)
add_library(solwave_tools
  tools/card_picture.cpp
  tools/card_text_checks.cpp
  tools/deck_check.cpp
  tools/deck_listing.cpp
  tools/printout_diff.cpp
  tools/punch_cards.cpp
  tools/punch_values.cpp
  tools/spec_file.cpp
  tools/stability.cpp
  tools/unread_cards.cpp
)
target_include_directories(solwave_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_tools PUBLIC solwave_deck solwave_printout solwave_cards fmt::fmt
  PRIVATE yaml-cpp)

# ---------------------------------------------------------------------------
# Card media below the card reader (port/cards/): column binary, EBCDIC,
# card images and SIMH's formats decoded into text cards and written back,
# through the 029 and 026 keypunch tables. They know the card reader and
# nothing above it; the picture of a deck, which walks it, is a tool.
add_library(solwave_cards cards/punch_codes.cpp cards/card_media.cpp)
target_include_directories(solwave_cards PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_cards PUBLIC solwave_fio fmt::fmt)

# The study of docs/arithmetic.md (docs/arithmetic/regenerate.sh runs it;
# tests/arith checks that its tables are up to date).
add_executable(arithmetic_study arith/study/arithmetic_study.cpp)
target_link_libraries(arithmetic_study PRIVATE solwave_deck solwave_analysis fmt::fmt)

# Figures as PNG and PDF, drawn from their SVG by librsvg on cairo, and the
# printed timesteps as an HTML animation (port/analysis/): for `solwave plot`
# and `solwave animate`.
# librsvg and cairo are linked only into the renderer module,
# solwave-render.so (analysis/figure_raster.hpp), which solwave_figures loads
# on the first PNG or PDF: a command that draws none does not load them.
# The module is built into lib/solwave/ of the build tree, which every
# binary of the build has on its run path (the top CMakeLists.txt), and
# installed to lib/solwave/ beside bin/ (packaging/CMakeLists.txt).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG_CAIRO REQUIRED IMPORTED_TARGET librsvg-2.0 cairo cairo-png cairo-pdf)
add_library(solwave_render MODULE analysis/figure_raster.cpp)
target_include_directories(solwave_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solwave_render PRIVATE fmt::fmt PkgConfig::RSVG_CAIRO)
set_target_properties(solwave_render PROPERTIES
  PREFIX "" OUTPUT_NAME solwave-render
  LIBRARY_OUTPUT_DIRECTORY ${SOLWAVE_MODULE_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The page's script is port/analysis/animation.js, embedded at build time.
set(animation_script ${CMAKE_CURRENT_BINARY_DIR}/generated/analysis/animation_script.hpp)
add_custom_command(OUTPUT ${animation_script}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/analysis/animation.js
    -DOUTPUT=${animation_script} -DNAME=kAnimationScript
    -P ${CMAKE_CURRENT_SOURCE_DIR}/analysis/embed_text.cmake
  DEPENDS analysis/animation.js analysis/embed_text.cmake
  COMMENT "Embedding analysis/animation.js")
add_library(solwave_figures analysis/figure_output.cpp analysis/animation.cpp ${animation_script})
target_include_directories(solwave_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(solwave_figures PUBLIC fmt::fmt PRIVATE ${CMAKE_DL_LIBS})
# Whatever links solwave_figures can draw a PNG only with the module built.
add_dependencies(solwave_figures solwave_render)
