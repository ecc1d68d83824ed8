// PRINT 2003,(Y(I),I=1,N) with FORMAT(10F10.5): the printout's table of
// positions, nine tenths of every byte it prints. The FORMAT is always the
// same shape, so its records are built here without the FORMAT walk or a
// call per item: ten fields of ten columns a record, the last record
// holding what is left (an empty list prints one empty record, as the
// general PrintStatement does).
//
// The records are formatted straight into the printer's block
// (Printer::record_space). A REAL is edited by a digit generator for F10.5
// alone (fixed_record.cpp); a DOUBLE PRECISION item by the exact path of
// exact_fixed.hpp. Both print the text of the general edit_f, byte for
// byte: tests/fortran_io/fixed_record_test.cpp checks the records against
// PrintStatement on edge values, and bench_exhaustive_f_edit --path record
// checks the field on every one of the 2^32 floats in both dialects.
#pragma once

#include <span>

#include "dialect.hpp"
#include "printer.hpp"

namespace solwave::fio {

// The records of PRINT (10F10.5), values, to printer (in its dialect).
void print_10f10_5(Printer& printer, std::span<const float> values);
void print_10f10_5(Printer& printer, std::span<const double> values);

namespace detail {
// The room write_f10_5 needs at out.
inline constexpr int f10_5_room = 32;
// F10.5 of a REAL, the 10 columns written at out (which must have room for
// f10_5_room characters; those after the field may be clobbered). Returns
// whether it printed as a number: false for NaN, Infinity and asterisks.
bool write_f10_5(char* out, float value, Dialect dialect);
// The ways write_f10_5_fields makes its fields: one by one, eight at a
// time in AVX2, sixteen at a time in AVX-512 (with VBMI, for the text's
// bytes), or the best of those the processor has (best_field_path()).
// All print the text of write_f10_5, byte for byte.
enum class FieldPath { scalar, avx2, avx512, best };
bool field_path_available(FieldPath path);
FieldPath best_field_path();
// The fields of values (at most ten: one record) at out, with room for
// f10_5_room characters past the last, the text of write_f10_5 for each;
// whether all printed as numbers. A path the processor lacks is taken as
// best.
bool write_f10_5_fields(char* out, std::span<const float> values, Dialect dialect,
                        FieldPath path = FieldPath::best);
}  // namespace detail

}  // namespace solwave::fio
