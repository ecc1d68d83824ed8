// Rules every fuzz target checks: the form of a deck error.
#pragma once

#include <string>
#include <string_view>

#include "fuzz/targets/targets.hpp"

namespace solwave::fuzz {

// "DECK:CARD:COLUMN: error: MESSAGE" for the deck named deck, one line of
// printable ASCII (a field's bytes are quoted as \xNN), CARD at most one
// past the cards read, COLUMN at least 1. Throws Finding. (A message that
// cites a FORMAT quotes its text as it is: with any_format, bytes that do
// not print are allowed, as the fuzzer's FORMATs hold them.)
void check_deck_error(std::string_view what, std::string_view deck, int cards_read,
                      bool any_format = false);

// Throws Finding(message) unless condition holds.
inline void require(bool condition, const std::string& message) {
  if (!condition) throw Finding(message);
}

}  // namespace solwave::fuzz
