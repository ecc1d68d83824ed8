// Feeding a RunSink (run_sink.hpp) from either input, one timestep at a time:
// a deck run in-process through the core, whose observer hands over the
// exact single-precision values the program works with, or a printout read
// back through printout::PrintoutStream.
#pragma once

#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "analysis/run_sink.hpp"
#include "fortran_io/card_reader.hpp"

namespace solwave::analysis {

enum class InputKind { deck, printout };

// From the input's first line: a printout's is PRINT 2000's "1" alone, a
// " TIMESTEP=" or "     N=" record, a form feed (a printout rendered for a
// line printer) or the CSV table's header; anything else is a deck.
InputKind detect_input(std::string_view first_line);

struct FeedOptions {
  // For a printout, which prints DX to F5.3 and DT to F7.5: the deck's values.
  std::optional<double> dx, dt;
  // For a deck, if given: called with its card reader after the program's
  // STOP, for the cards no READ takes (the command warns of them as run does).
  std::function<void(fio::CardReader&)> after_stop;
};

// Reads in to its end, feeding sink. A bad deck throws fio::DeckError, a bad
// printout printout::PrintoutError; the core's warnings go to core_warnings
// as whole lines, the feed's own (a printed DX or DT too coarse) to warn
// as messages without a place.
InputKind feed_input(std::istream& in, const std::string& name, RunSink& sink,
                     const FeedOptions& options, std::ostream& core_warnings,
                     const std::function<void(const std::string&)>& warn);

// The error bound of a value printed with `decimals` decimals: half a unit
// of its last digit.
inline double printed_half_unit(int decimals) {
  double unit = 1;
  for (int i = 0; i < decimals; ++i) unit /= 10;
  return unit / 2;
}
inline constexpr int kDxDecimals = 3;  // F5.3 of FORMAT 2001
inline constexpr int kDtDecimals = 5;  // F7.5

}  // namespace solwave::analysis
