// The one error type of bad input: a deck, a card and a column, and what is
// wrong there. Its what() is "DECK:CARD:COLUMN: error: MESSAGE", so that the
// command prints it behind "solwave: ".
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "quoting/printable.hpp"

namespace solwave::fio {

class DeckError : public std::runtime_error {
 public:
  DeckError(std::string deck, int card, int column, std::string message);

  const std::string& deck() const { return deck_; }
  int card() const { return card_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string deck_;
  int card_;
  int column_;
  std::string message_;
};

// Card text as a message quotes it (quoting/printable.hpp), by the name
// the runtime's callers use.
using quoting::printable;

}  // namespace solwave::fio
