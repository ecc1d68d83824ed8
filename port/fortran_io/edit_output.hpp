// Output editing of one data item (Iw, Fw.d), appended to a record.
//
// Fw.d rounds the exact binary value of the item to d decimals, ties to even,
// as both gfortran 12 and libf2c do. The dialects differ only in the optional
// leading zero, the sign of a printed zero, and the spelling of NaN and
// Infinity (measured: tests/data/fortran_io/README.md, "Output rules found").
#pragma once

#include <cstdint>
#include <string>

#include "dialect.hpp"

namespace solwave::fio {

// Iw: right-justified, '-' for negatives, w asterisks when it does not fit.
void edit_i(std::string& record, std::int64_t value, int w);

// Fw.d of a REAL (single precision) or DOUBLE PRECISION item.
void edit_f(std::string& record, float value, int w, int d, Dialect dialect);
void edit_f(std::string& record, double value, int w, int d, Dialect dialect);

// Whether Fw.d prints value as a number: not NaN, Infinity or w asterisks.
bool f_prints_a_number(float value, int w, int d, Dialect dialect);
bool f_prints_a_number(double value, int w, int d, Dialect dialect);
// A magnitude up to which Fw.d prints every value as a number, the quick
// test before f_prints_a_number: 10^(w-d-2) - 1, which rounds to at most
// w-d-2 digits before the point and leaves room for a sign; 0 when w has
// no room for a sign, a digit and the point beside d decimals.
double f_number_bound(int w, int d);

namespace detail {
// Fw.d by fmt alone, without the exact path edit_f takes when w + d <= 19
// (exact_fixed.hpp): the reference the exact path is checked against.
void edit_f_general(std::string& record, double value, int w, int d, Dialect dialect);

// What edit_f appends, written instead at out, which must have room for
// max(w, write_f_room) characters (those after the w of the field may be
// clobbered): for PrintStatement, which builds its records in place.
inline constexpr int write_f_room = 32;
void write_f(char* out, float value, int w, int d, Dialect dialect);
void write_f(char* out, double value, int w, int d, Dialect dialect);
}  // namespace detail

}  // namespace solwave::fio
