// The picture of a deck read back: the holes of each card, found in the
// SVG by their place on the card, are the deck's cards.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tools/card_picture.hpp"
#include "cards/media_helpers.hpp"
#include "support/files.hpp"

namespace solwave::test {
namespace {

using cards::CardGeometry;

const std::string kSource = SOLWAVE_SOURCE_DIR;

struct ReadBack {
  std::map<int, cards::CardPunches> punches;  // by card number
  std::map<int, int> fields, implied_points;
};

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!value) return "";
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

ReadBack read_back(const std::string& svg) {
  ReadBack back;
  xmlDoc* doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "deck.svg", nullptr, 0);
  EXPECT_NE(doc, nullptr);
  if (!doc) return back;
  for (xmlNode* g = xmlDocGetRootElement(doc)->children; g; g = g->next) {
    if (g->type != XML_ELEMENT_NODE || attribute(g, "class") != "card") continue;
    const int card = std::stoi(attribute(g, "data-card"));
    cards::CardPunches& punches = back.punches[card];
    for (xmlNode* item = g->children; item; item = item->next) {
      if (item->type != XML_ELEMENT_NODE) continue;
      const std::string kind = attribute(item, "class");
      if (kind == "field") ++back.fields[card];
      if (kind == "implied-point") ++back.implied_points[card];
      if (kind != "hole") continue;
      const double x = std::stod(attribute(item, "x")) + std::stod(attribute(item, "width")) / 2;
      const double y = std::stod(attribute(item, "y")) + std::stod(attribute(item, "height")) / 2;
      const double column = (x - CardGeometry::first_column_x) / CardGeometry::column_pitch + 1;
      const double row = (y - CardGeometry::first_row_y) / CardGeometry::row_pitch;
      EXPECT_NEAR(column, std::round(column), 1e-6);
      EXPECT_NEAR(row, std::round(row), 1e-6);
      const int c = static_cast<int>(std::lround(column)), r = static_cast<int>(std::lround(row));
      const bool on_card = c >= 1 && c <= 80 && r >= 0 && r < 12;
      EXPECT_TRUE(on_card) << "a hole at column " << column << ", row " << row;
      if (!on_card) continue;
      punches[static_cast<std::size_t>(c) - 1] |= cards::row_bit(cards::kRowNames[r]);
    }
  }
  xmlFreeDoc(doc);
  return back;
}

// Every deck of decks/, drawn under each keypunch, reads back as its cards
// under that keypunch's table.
TEST(CardPicture, TheHolesReadBackAsTheDeck) {
  for (const std::string& name : deck_names(kSource)) {
    const std::string text = read_file(kSource + "/decks/" + name + ".deck");
    for (cards::Keypunch keypunch : cards::kKeypunches) {
      SCOPED_TRACE(name + " " + cards::keypunch_option(keypunch));
      const auto pictures = cards::picture_cards(text, name, keypunch, fio::BlankMode::null);
      const ReadBack back = read_back(cards::render_cards_svg(pictures, name, keypunch));
      std::string deck;
      for (const auto& [number, punches] : back.punches) {
        for (cards::Punches p : punches) deck += cards::character(keypunch, p).value_or('?');
        deck += '\n';
      }
      EXPECT_EQ(back.punches.size(), pictures.size());
      EXPECT_EQ(deck, padded_cards(text));
    }
  }
}

// The fields marked on each card are the ones the program's READs take.
TEST(CardPicture, MarksTheFieldsOfEachRead) {
  const std::string text = read_file(kSource + "/decks/fig06.deck");
  const auto pictures =
      cards::picture_cards(text, "fig06", cards::Keypunch::ibm029, fio::BlankMode::null);
  const ReadBack back =
      read_back(cards::render_cards_svg(pictures, "fig06", cards::Keypunch::ibm029));
  EXPECT_EQ(back.fields.at(1), 5);  // MASS, G, ALPHA, DX, T0
  EXPECT_EQ(back.fields.at(2), 3);  // N, ITEN, IEND
  EXPECT_EQ(back.fields.at(3), 5);  // DT, EPS, ITEPS, KMAX, IPRINT
  EXPECT_EQ(pictures[0].statement, "READ 1003 (8F10.5)");
  EXPECT_EQ(pictures[1].statement, "READ 1001 (16I5)");
  EXPECT_TRUE(back.implied_points.empty());
  // A value punched without its point gets the implied point's mark:
  // "      1000" in F10.5 is .01, the point five columns from the right.
  const std::string implied =
      "      1000        0.        0.       .02       10.\n" + text.substr(text.find('\n') + 1);
  const auto marked =
      cards::picture_cards(implied, "implied", cards::Keypunch::ibm029, fio::BlankMode::null);
  ASSERT_EQ(marked[0].fields.size(), 5u);
  EXPECT_TRUE(marked[0].fields[0].implied_point);
  EXPECT_FALSE(marked[0].fields[1].implied_point);
  const ReadBack marks =
      read_back(cards::render_cards_svg(marked, "implied", cards::Keypunch::ibm029));
  EXPECT_EQ(marks.implied_points.at(1), 1);
}

}  // namespace
}  // namespace solwave::test
