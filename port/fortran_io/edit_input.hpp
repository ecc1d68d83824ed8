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

// Each returns false and fills error when the field is not a valid number.
// field is exactly the w characters of the field (already cut short by a
// comma or the end of the card, and padded as the reader decides).
bool convert_i(std::string_view field, BlankMode blank, std::int64_t& value,
               InputConversionError& error);
bool convert_f(std::string_view field, int d, BlankMode blank, float& value,
               InputConversionError& error);
bool convert_f(std::string_view field, int d, BlankMode blank, double& value,
               InputConversionError& error);

}  // namespace solwave::fio
