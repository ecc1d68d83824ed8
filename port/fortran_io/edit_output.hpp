// Output editing of one data item (Iw, Fw.d), appended to a record.
//
// Fw.d rounds the exact binary value of the item to d decimals, ties to even,
// as both gfortran 12 and libf2c do. The dialects differ only in the optional
// leading zero, the sign of a printed zero, and the spelling of NaN and
// Infinity (see shared notes, "Output").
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

}  // namespace solwave::fio
