// Input conversion of one field (Iw, Fw.d) from the text of a card.
//
// A REAL is converted from the decimal digits straight to single precision
// with correct rounding (never through double), as gfortran does.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "dialect.hpp"

namespace solwave::fio {

// Why a field could not be read; the caller adds the card and columns.
struct InputConversionError {
  std::string message;  // e.g. "letter 'X' in an integer field"
  int column_in_field;  // 0-based offset in the field of the bad character
};

// Where the field comes from. gfortran 12 reads a few fields of an external
// record (a deck) differently from the same text in an internal file, as
// measured (tests/robustness/data/external_reads.tsv against
// tests/data/fortran_io/input.tsv), all under BLANK='NULL' but the NUL:
//   - a sign followed by blanks, at least one, to the end of the field:
//     an I field "-    " is 0, an exponent "1.5E+ " or "1.5- " is E+0;
//   - a NUL byte ends an I field: "12\0 34" is 12 (in F fields it is an
//     error in both).
enum class FieldSource { internal_file, external_record };

// Each returns false and fills error when the field is not a valid number.
// field is exactly the w characters of the field (already cut short by a
// comma or the end of the card, and padded as the reader decides).
bool convert_i(std::string_view field, BlankMode blank, std::int64_t& value,
               InputConversionError& error, FieldSource source = FieldSource::internal_file);
bool convert_f(std::string_view field, int d, BlankMode blank, float& value,
               InputConversionError& error, FieldSource source = FieldSource::internal_file);
bool convert_f(std::string_view field, int d, BlankMode blank, double& value,
               InputConversionError& error, FieldSource source = FieldSource::internal_file);

}  // namespace solwave::fio
