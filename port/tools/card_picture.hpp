// A deck drawn as punched cards (SVG), one card a panel in the look of an
// IBM 5081 general-purpose card: 80 columns; rows 12 and 11 at the top
// edge, then 0 to 9 with their digits printed in every column; a
// rectangular hole for every punch; the characters interpreted along the
// top edge; the column numbers printed under row 0 and row 9. Above each
// card, the fields of the FORMAT that reads it, as `solwave check` lists
// them: the variable, its edit descriptor and columns, and a mark where an
// F field without a punched point has its implied decimal point.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cards/card_media.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/dialect.hpp"
#include "fortran_io/edit_input.hpp"
#include "tools/unread_cards.hpp"

namespace solwave::cards {

struct PictureField {
  int first_column = 0, last_column = 0;  // 1-based, inclusive
  std::string variable;                   // "MASS"
  char descriptor = 'F';                  // 'I' or 'F'
  int width = 0, digits = 0;
  bool implied_point = false;  // an F field with no '.' punched
};

struct PictureCard {
  int number = 0;
  std::string text;  // the card as read, 80 columns
  CardPunches punches{};
  std::string statement;  // "READ 1003 (8F10.5)", or "" for a card no READ takes
  std::vector<PictureField> fields;
};

// Which cards a picture draws: from..to (1-based, inclusive). A browser
// opens a picture of kMaxCardsDrawn cards (6 MB, each card about 31 KB of
// SVG) at once; a deck of more is drawn in parts.
constexpr int kMaxCardsDrawn = 200;
struct CardRange {
  int from = 1, to = kMaxCardsDrawn;
};

// What picture_cards read: the cards drawn, how many cards it read in all,
// whether it read the deck to its end, and the warnings of the cards never
// read (unread_cards.hpp), which every command words alike.
struct DeckPicture {
  std::vector<PictureCard> cards;
  int cards_read = 0;
  bool whole_deck = true;
  std::vector<tools::UnreadCardWarning> unread;
};

// The cards of range that the reader reads, punched on the keypunch, with
// the READ and the fields of each as the program's walk of the deck takes
// them, in one pass (a card after a bad field or after the STOP has no
// fields): memory for the cards drawn alone. After the STOP the cards are
// read up to the first that cannot be decoded (unread_cards.hpp); after a
// bad field, no further than the range. A card that cannot be decoded before
// the STOP throws fio::DeckError, as a run stops there.
DeckPicture picture_cards(fio::CardReader& reader, Keypunch keypunch, CardRange range = {});
// The same of a text deck (blank: as run --blank reads its fields).
std::vector<PictureCard> picture_cards(const std::string& deck_text, const std::string& deck,
                                       Keypunch keypunch, fio::BlankMode blank);

// The SVG of the cards, written a card at a time to write; title names the
// deck, the line under it says which cards of how many are drawn.
void write_cards_svg(const std::vector<PictureCard>& cards, const std::string& title,
                     const std::string& count, Keypunch keypunch,
                     const std::function<void(std::string_view)>& write);
// The same, whole: title names the deck.
std::string render_cards_svg(const std::vector<PictureCard>& cards, const std::string& title,
                             Keypunch keypunch);

// The picture's geometry, for the tests that read the holes back.
struct CardGeometry {
  static constexpr double width = 737.5, height = 325;  // 7 3/8 by 3 1/4 inches
  static constexpr double column_pitch = 8.7, first_column_x = 25.1;
  static constexpr double row_pitch = 25, first_row_y = 25;  // row 12's centre
  static constexpr double hole_width = 5.5, hole_height = 12.5;
  static constexpr double panel_top = 40, panel_gap = 20;
};

}  // namespace solwave::cards
