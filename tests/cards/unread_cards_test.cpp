// A card after the program's STOP that cannot be decoded, on every medium:
// every command that reads the deck (check, run, plot, analyze, animate,
// cards show) says the same of it, a warning at its card and column that it
// is never read and why it is no card, and none of them fails or aborts.
// And the bounds of cards show: the cards it draws, its memory.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/command.hpp"
#include "support/files.hpp"
#include "support/sanitized.hpp"

namespace solwave::test {
namespace {

const std::string kSolwave = SOLWAVE_BINARY;

std::string temporary(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("solwave-unread-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

void write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

struct Medium {
  std::string option;  // --cards, "" for auto
  std::string to;      // cards convert --to
  std::string bad;     // appended after the deck's last card
  std::string place;   // ":CARD:COLUMN: warning: card 7 is never read: ..." after the name
};

const std::string kStop =
    "card 7 is never read: the program stops (STOP) after card 6; nor can it be decoded: ";

const Medium kMedia[] = {
    {"", "text", std::string(70000, 'X'),
     ":7:65537: warning: " + kStop +
         "card 7 is longer than 65536 columns: not a card of a deck (a card is 80 columns; a "
         "FORMAT reads no further)"},
    {"--cards image", "image", "A",
     ":7:2: warning: " + kStop +
         "the deck ends inside the card: a record of 1 byte, where 80-byte card images have 80"},
    {"", "ebcdic", "A",
     ":7:2: warning: " + kStop +
         "the deck ends inside the card: a record of 1 byte, where EBCDIC card images have 80"},
    // A 7-8-9 card: rows 7, 8 and 9 of column 1, the low nibble of its
    // second byte... rows 6-9 sit in the high half of the first byte.
    {"", "column-binary", std::string("\x70\x00", 2) + std::string(158, '\0'),
     ":7:1: warning: " + kStop +
         "column 1 is punched 7-8-9, which the 029 has no character for, nor has any other "
         "keypunch table"},
    // A CBN parity error: a first byte with its mark and no bits.
    {"", "simh-cbn", std::string("\x80") + std::string(159, '\x40'),
     ":7:1: warning: " + kStop +
         "parity error in column 1: byte 1 of the card (0x80, rows 12 to 3) has even parity, "
         "where CBN has odd"},
    {"", "simh-bcd", "\x81",
     ":7:1: warning: " + kStop +
         "parity error in column 1: BCD byte 0x81 has odd parity, where BCD has even"},
};

TEST(UnreadCards, EveryCommandSaysTheSameOnEveryMedium) {
  const std::string svg = temporary("p.svg"), html = temporary("a.html");
  for (const Medium& medium : kMedia) {
    SCOPED_TRACE(medium.to);
    const std::string deck = temporary("fig06." + medium.to);
    const CommandOutcome converted = run_shell(kSolwave + " cards convert --to " + medium.to + " " +
                                               source_deck("fig06") + " -o " + deck);
    ASSERT_EQ(converted.status, 0) << converted.err;
    std::ofstream(deck, std::ios::binary | std::ios::app) << medium.bad;
    const std::string warning = "solwave: " + deck + medium.place + "\n";
    const std::string options = medium.option.empty() ? "" : " " + medium.option;
    for (const std::string& command :
         {std::string("check -q"), std::string("run"), "plot -o " + svg, std::string("analyze"),
          "animate -o " + html, "cards show -o " + svg}) {
      SCOPED_TRACE(command);
      const CommandOutcome o = run_shell(kSolwave + " " + command + options + " " + deck);
      EXPECT_EQ(o.status, command == "check -q" ? 1 : 0) << o.err;
      EXPECT_NE(o.err.find(warning), std::string::npos) << o.err;
      EXPECT_EQ(o.err.find(": error: "), std::string::npos) << o.err;
    }
    std::filesystem::remove(deck);
  }
  std::filesystem::remove(svg);
  std::filesystem::remove(html);
}

// 20,000 empty lines made a 547 MB picture at 1.0 GB of memory: it draws at
// most 200 cards, says which, and holds only those.
TEST(UnreadCards, CardsShowDrawsABoundedRangeInBoundedMemory) {
  const std::string deck = temporary("newlines.deck"), svg = temporary("n.svg");
  write(deck, std::string(20000, '\n'));
  const CommandOutcome o =
      run_shell("/usr/bin/time -f '%M' " + kSolwave + " cards show " + deck + " -o " + svg);
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string picture = read_file(svg);
  EXPECT_NE(picture.find("(cards 1-200 of a deck of more than 200 drawn; --cards-from and "
                         "--cards-to draw others"),
            std::string::npos);
  std::size_t cards = 0;
  for (std::size_t at = 0; (at = picture.find("<g class=\"card\"", at)) != std::string::npos; ++at)
    ++cards;
  EXPECT_EQ(cards, 200u);
  EXPECT_LT(picture.size(), 8u << 20);
  // Under ASan the peak resident memory is its shadow's, not solwave's.
  if (!solwave::test::sanitized())
    EXPECT_LT(std::stol(o.err.substr(o.err.rfind('\n', o.err.size() - 2) + 1)), 100000)
        << "KB of memory: " << o.err;
  // Another range of the same deck; and one too wide for a browser.
  const CommandOutcome range =
      run_shell(kSolwave + " cards show --cards-from 19999 " + deck + " -o " + svg);
  ASSERT_EQ(range.status, 0) << range.err;
  EXPECT_NE(read_file(svg).find("(cards 19999-20000 of 20000 drawn"), std::string::npos);
  EXPECT_TRUE(fails_saying(
      run_shell(kSolwave + " cards show --cards-from 1 --cards-to 201 " + deck),
      "solwave: error: --cards-from 1 --cards-to 201: a picture draws 1 to 200 cards"));
  std::filesystem::remove(deck);
  std::filesystem::remove(svg);
  if (solwave::test::sanitized())
    GTEST_SKIP() << "the memory bound is not checked: under ASan the peak is its shadow's";
}

TEST(UnreadCards, CardsShowDrawsSvgOnly) {
  const std::string png = temporary("x.png");
  EXPECT_TRUE(refused(run_shell(kSolwave + " cards show -o " + png + " " + source_deck("fig06")),
                      "solwave: " + png +
                          ": error: not written: cards show draws SVG only; name the file .svg\n"));
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_TRUE(fails_saying(run_shell(kSolwave + " cards show --format png " + source_deck("fig06")),
                           "--format: 'png' is not one of svg"));
}

}  // namespace
}  // namespace solwave::test
