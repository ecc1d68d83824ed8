#include "fuzz/targets/checks.hpp"

#include <charconv>

namespace solwave::fuzz {

namespace {
// Reads the decimal number at text[at...] up to ':'; -1 when there is none.
long number_before_colon(std::string_view text, std::size_t& at) {
  const std::size_t colon = text.find(':', at);
  if (colon == std::string_view::npos || colon == at) return -1;
  long value = -1;
  const auto result = std::from_chars(text.data() + at, text.data() + colon, value);
  if (result.ptr != text.data() + colon) return -1;
  at = colon + 1;
  return value;
}
}  // namespace

void check_deck_error(std::string_view what, std::string_view deck, int cards_read,
                      bool any_format) {
  const std::string message(what);
  require(what.substr(0, deck.size() + 1) == std::string(deck) + ":",
          "a deck error that does not begin with the deck's name: " + message);
  std::size_t at = deck.size() + 1;
  const long card = number_before_colon(what, at);
  const long column = number_before_colon(what, at);
  require(card >= 1 && card <= cards_read + 1,
          "a deck error at a card that was neither read nor awaited: " + message);
  require(column >= 1, "a deck error without a column: " + message);
  require(what.substr(at, 8) == " error: " && what.size() > at + 8,
          "a deck error not of the form DECK:CARD:COLUMN: error: " + message);
  if (any_format) return;
  for (char c : what)
    require(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f,
            "a deck error with a byte that does not print: " + message);
}

}  // namespace solwave::fuzz
