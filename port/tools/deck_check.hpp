// `solwave check`: reads a deck as the 1972 program would, through the same
// walk of its cards as `solwave run` (deck/deck_walk.hpp), without running
// it; lists every card under a column ruler with each field read from it,
// and reports what the deck's author may not have meant.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <ostream>
#include <string>

#include "fortran_io/dialect.hpp"
#include "tools/stability.hpp"

namespace solwave::tools {

struct CheckOptions {
  fio::BlankMode blank = fio::BlankMode::null;
  bool listing = true;  // false: the diagnostics alone
};

struct CheckResult {
  int warnings = 0;
  int errors = 0;  // 0 or 1: the first error ends the walk, as it ends a run
  int cards = 0;   // cards in the deck, read or not
  // The items the listing visited (cards, fields, statements, diagnostics):
  // a test holds it proportional to the deck's size.
  std::size_t listing_visits = 0;
  // 0 clean, 1 warnings, 2 an error.
  int status() const { return errors ? 2 : warnings ? 1 : 0; }
};

// The listing goes to listing; each diagnostic, as
// "DECK:CARD:COLUMN: warning: MESSAGE" (or "error"; the command puts its
// name before it), goes to diagnostics and is repeated in the listing under its card.
CheckResult check_deck(std::istream& deck, const std::string& name, const CheckOptions& options,
                       std::ostream& listing, std::ostream& diagnostics);

}  // namespace solwave::tools
