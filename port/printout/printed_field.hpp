// One printed field read as a number. The program's fields (Iw, Fw.d of
// FORMATs 2001 to 2004) as either runtime spells them: gfortran "0.50000",
// "-0.00000", "NaN", "Infinity", "Inf"; libf2c ".50000", "nan", "-nan",
// "inf", "-inf"; a field of asterisks (X3.9-1978 13.5.9). The common F10.5
// shape is checked as plain_field.hpp checks it, the one definition of it.
// And the fields of `run --format csv`: fmt's shortest decimals.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "printout/printout_reader.hpp"

namespace solwave::printout {

// The kind of a printed field, nullopt when it is no number of either
// runtime's spelling; with number not null, its value too (NaN for
// asterisks and NaN, +-inf for an infinity).
std::optional<Value::Kind> classify(std::string_view field, double* number);

// The field as a Value (its text kept), nullopt when it is none.
std::optional<Value> parse_value(std::string_view field);

// A value the source does not carry (a CSV table's EPS), or a field whose
// first column a line printer took (text: what is left).
Value absent_value(std::string text = {});

// A CSV field of `run --format csv`: a shortest decimal, or "nan", "-nan",
// "inf", "-inf"; and a whole number of a CSV field.
std::optional<Value> csv_value(std::string_view field);
std::optional<long> csv_whole(std::string_view field);

}  // namespace solwave::printout
