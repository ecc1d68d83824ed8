// The cards after the program's STOP, which no READ takes. Every command
// that reads a deck to its STOP (run, check, plot, analyze, animate, cards
// show) reads the rest here and says what these warnings say, so that each
// says the same of the same card: that it is never read, and, for one that
// cannot be decoded (a record cut short, a parity error, a punch no
// keypunch table reads, a line longer than a card), why not.
#pragma once

#include <string>
#include <vector>

#include "fortran_io/card_reader.hpp"

namespace solwave::tools {

struct UnreadCardWarning {
  int card = 0;
  int column = 1;
  std::string message;  // "card 7 is never read: the program stops (STOP) after card 6"
};

// Reads reader, whose last card read is the one the STOP came after, to the
// end of the deck, or up to the first card that cannot be decoded, after
// which nothing more is read (a medium's records cannot be found again past
// a bad one). The warnings: one for the cards read, if any; one for the card
// that could not be decoded, at its card and column. A read that fails (an
// I/O error) is not caught.
std::vector<UnreadCardWarning> read_unread_cards(fio::CardReader& reader);

// Whether the message of an error at a card the reader never gave is the
// end of the deck (a READ that needs a card: fio::ReadStatement words it
// "end of deck: ..."), not a card that cannot be decoded.
bool ends_the_deck(const std::string& message);

}  // namespace solwave::tools
