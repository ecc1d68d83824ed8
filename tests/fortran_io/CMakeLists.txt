# One test executable per unit of port/fortran_io. The tables under
# tests/data/fortran_io come from real gfortran and f2c runs
# (make_tables.sh there); the tests only read them.
foreach(unit deck_error format edit_output edit_input printer card_reader fixed_record printer_writer)
  add_solwave_test(fio_${unit}_test SOURCES ${unit}_test.cpp LIBS solwave_fio)
endforeach()
# The exact path of Fw.d against the general one (edit_f_exact_test.cpp).
add_solwave_test(fio_edit_f_exact_test SOURCES edit_f_exact_test.cpp LIBS solwave_fio)
# The exhaustive check of F10.5 (bench/exhaustive_f_edit.cpp): every one
# of the 2^32 floats in both dialects, the exact path against fmt, and the
# printout's digit generator by each path the processor has against the
# exact path. Minutes to an hour of CPU: labelled exhaustive (and slow), left
# out of the default workflow's test step, run by `ctest -L exhaustive`.
# (Not where bench/ is left out, as in the sanitize build.)
if(TARGET bench_exhaustive_f_edit)
  add_test(NAME exhaustive_f10_5_record COMMAND bench_exhaustive_f_edit --path record)
  add_test(NAME exhaustive_f10_5_exact COMMAND bench_exhaustive_f_edit)
  set_tests_properties(exhaustive_f10_5_record exhaustive_f10_5_exact PROPERTIES
    LABELS "exhaustive;slow" TIMEOUT 14400)
endif()
# The carriage-control renderer (carriage.hpp), as asa(1) renders a printout.
add_solwave_test(fio_carriage_test SOURCES carriage_test.cpp LIBS solwave_fio)
