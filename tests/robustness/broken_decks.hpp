// Seeded broken decks: valid generated decks (tests/crosscheck/
// deck_generator) with a card spoilt the way real decks are spoilt, for the
// cross-check against the gfortran build.
#pragma once

#include <cstdint>
#include <string>

namespace solwave::test {

struct BrokenDeck {
  std::string text;
  std::string what;  // the seed, the generated deck's summary and the mutations made
};

// One or two mutations, chosen by the seed, of the deck generate_deck(seed)
// makes: a letter, a stray sign, a second decimal point, an exponent
// without digits, a comma, a blanked field, a sign before blanks, a digit
// changed, IPRINT = 0, a NUL or other byte that does not print, a lone
// carriage return, a card dropped, doubled or of binary noise, the deck cut
// at a card or in the middle of one.
BrokenDeck generate_broken_deck(std::uint64_t seed);

}  // namespace solwave::test
