// The card media through the command: cards convert and show, --cards
// and --keypunch on run, check and plot, punch --cards, the note of
// auto-detection and the 026/029 pitfall's message.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/command.hpp"
#include "support/files.hpp"

namespace solwave::test {
namespace {

const std::string kSource = SOLWAVE_SOURCE_DIR;
const std::string kSolwave = SOLWAVE_BINARY;

std::string temporary(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("solwave-cards-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// solwave cards convert OPTIONS DECK -o MEDIA, which must succeed.
void convert(const std::string& options, const std::string& deck, const std::string& media) {
  const CommandOutcome o =
      run_shell(kSolwave + " cards convert " + options + " " + deck + " -o " + media);
  ASSERT_EQ(o.status, 0) << o.err;
}

TEST(CardsCommand, EveryMediumRunsToTheGoldenPrintoutInBothEngines) {
  const std::string golden = read_file(kSource + "/golden/gfortran/fig06.out");
  for (const std::string format : {"image", "ebcdic", "column-binary", "simh-cbn", "simh-bcd"}) {
    const std::string media = temporary("fig06." + format);
    ASSERT_NO_FATAL_FAILURE(
        convert("--keypunch 026-fortran --to " + format, source_deck("fig06"), media));
    for (const std::string engine : {"core", "literal"}) {
      const CommandOutcome run = run_shell(kSolwave + " run --engine " + engine + " --cards " +
                                           format + " --keypunch 026-fortran " + media);
      EXPECT_EQ(run.status, 0) << format << " " << run.err;
      EXPECT_EQ(run.out, golden) << format;
      EXPECT_EQ(run.err, "");
    }
    const CommandOutcome automatic = run_shell(kSolwave + " run --keypunch 026-fortran " + media);
    EXPECT_EQ(automatic.out, golden) << format;
    if (format == "image") {
      EXPECT_EQ(automatic.err, "");  // today's card images: text, as before
    } else {
      EXPECT_NE(automatic.err.find("solwave: " + media + ": note: read as "), std::string::npos)
          << automatic.err;
      EXPECT_NE(automatic.err.find("(--cards " + format + ")"), std::string::npos);
    }
    // Back to text: the deck's cards, trailing blanks left off.
    const CommandOutcome back =
        run_shell(kSolwave + " cards convert --keypunch 026-fortran --to text " + media);
    EXPECT_EQ(back.out, read_file(kSource + "/decks/fig06.deck")) << format;
    std::filesystem::remove(media);
  }
}

TEST(CardsCommand, ThePlusPitfallSaysWhatThe026Punched) {
  const std::string deck = temporary("pitfall.deck"), media = temporary("pitfall.cbn");
  // decks/fig06.deck with T0 punched as 1.E+01, the same 10.
  ASSERT_EQ(run_shell("sed '1s/       10\\.$/    1.E+01/' " + kSource + "/decks/fig06.deck > " +
                      deck)
                .status,
            0);
  ASSERT_NO_FATAL_FAILURE(convert("--keypunch 026-fortran --to simh-cbn", deck, media));
  const CommandOutcome wrong = run_shell(kSolwave + " run " + media);
  EXPECT_TRUE(refused(
      wrong,
      "solwave: " + media +
          ": note: read as SIMH CBN cards (160 six-bit bytes a card, odd "
          "parity), the punches with the 029's codes (--cards simh-cbn)\n"
          "solwave: " +
          media +
          ":1:48: error: bad real \"1.E&01\" in columns 41-50 read as T0 "
          "by FORMAT 1003 (8F10.5): character '&' in the exponent of a real field; column 48 "
          "is punched 12, '&' on the 029; on the 026 FORTRAN it reads '+' (--keypunch "
          "026-fortran)\n"));
  const CommandOutcome right = run_shell(kSolwave + " run --keypunch 026-fortran " + media);
  EXPECT_EQ(right.status, 0);
  EXPECT_EQ(right.out, read_file(kSource + "/golden/gfortran/fig06.out"));
  std::filesystem::remove(deck);
  std::filesystem::remove(media);
}

TEST(CardsCommand, CheckPlotAndPunchTakeTheMedia) {
  const std::string media = temporary("fig06.bcd");
  ASSERT_NO_FATAL_FAILURE(convert("--to simh-bcd", source_deck("fig06"), media));
  const CommandOutcome check = run_shell(kSolwave + " check --cards simh-bcd " + media);
  const CommandOutcome text_check = run_shell(kSolwave + " check " + kSource + "/decks/fig06.deck");
  EXPECT_EQ(check.status, text_check.status);
  EXPECT_NE(check.out.find("READ 1003,MASS,G,ALPHA,DX,T0"), std::string::npos);
  const CommandOutcome plot = run_shell(kSolwave + " plot --figure 6 --cards simh-bcd " + media);
  const CommandOutcome text_plot =
      run_shell(kSolwave + " plot --figure 6 " + kSource + "/decks/fig06.deck");
  EXPECT_EQ(plot.status, 0) << plot.err;
  EXPECT_EQ(plot.out, text_plot.out);
  const CommandOutcome analyze =
      run_shell(kSolwave + " analyze --figure 6 --cards simh-bcd " + media);
  EXPECT_EQ(analyze.out,
            run_shell(kSolwave + " analyze --figure 6 " + kSource + "/decks/fig06.deck").out);
  // punch --cards writes the medium that cards convert writes.
  const CommandOutcome punched = run_shell(kSolwave +
                                           " punch --kmax 300 --iprint 5 --eps .02 "
                                           "--left 60,50,40,30,20,10 --cards column-binary");
  const CommandOutcome text = run_shell(kSolwave +
                                        " punch --kmax 300 --iprint 5 --eps .02 "
                                        "--left 60,50,40,30,20,10");
  ASSERT_EQ(punched.status, text.status);
  const std::string text_deck = temporary("punched.deck");
  ASSERT_EQ(run_shell(kSolwave +
                      " punch --kmax 300 --iprint 5 --eps .02 --left 60,50,40,30,20,10 -o " +
                      text_deck)
                .status,
            text.status);
  EXPECT_EQ(punched.out,
            run_shell(kSolwave + " cards convert --to column-binary " + text_deck).out);
  EXPECT_EQ(punched.out.size() % 160, 0u);
  std::filesystem::remove(media);
  std::filesystem::remove(text_deck);
}

// check names the punches of the columns it warns about, on a medium of punches.
TEST(CardsCommand, CheckListsThePunchesOfEachWarnedColumn) {
  const std::string media = temporary("implied.cbn");
  ASSERT_NO_FATAL_FAILURE(convert("--to simh-cbn", source_deck("implied-decimals"), media));
  const CommandOutcome check = run_shell(kSolwave + " check -q " + media);
  EXPECT_EQ(check.status, 1);
  EXPECT_NE(check.err.find("solwave: " + media +
                           ":1:1: warning: MASS \"      1000\" in columns "
                           "1-10 has no decimal point: F10.5 reads it as 0.01, its last 5 digits "
                           "being decimals; punch the point where it belongs [columns 1-10 are "
                           "punched blank blank blank blank blank blank 1 0 0 0]\n"),
            std::string::npos)
      << check.err;
  // A text deck's warnings are as they were.
  const CommandOutcome text =
      run_shell(kSolwave + " check -q " + kSource + "/decks/implied-decimals.deck");
  EXPECT_EQ(text.err.find("punched"), std::string::npos);
  std::filesystem::remove(media);
}

TEST(CardsCommand, BadMediaAndBadFiles) {
  const CommandOutcome bcd =
      run_shell(kSolwave + " run --cards simh-bcd " + kSource + "/decks/fig06.deck");
  EXPECT_EQ(bcd.status, 2);
  EXPECT_EQ(bcd.err, "solwave: " + kSource +
                         "/decks/fig06.deck:1:1: error: the card's first byte "
                         "0x20 has no record mark (bit 7): a BCD card begins with one\n");
  const CommandOutcome zero = run_shell(kSolwave + " cards convert --cards simh-cbn /dev/zero");
  EXPECT_EQ(zero.status, 2);
  EXPECT_EQ(zero.err,
            "solwave: /dev/zero:1:1: error: the card's first byte 0x00 has no record "
            "mark (bit 7): a CBN card is 160 bytes\n");
  const CommandOutcome directory = run_shell(kSolwave + " cards show " + kSource + "/decks");
  EXPECT_EQ(directory.status, 2);
  EXPECT_EQ(directory.err, "solwave: " + kSource +
                               "/decks:0:0: error: cannot read the deck: it is a "
                               "directory, not a file of cards\n");
  // Only where /dev/full is the device (a shell's "> /dev/full" would make a file).
  if (std::filesystem::is_character_file("/dev/full")) {
    const CommandOutcome full = run_shell(kSolwave + " cards convert --to ebcdic " + kSource +
                                          "/decks/fig06.deck > /dev/full");
    EXPECT_EQ(full.status, 2);
    EXPECT_EQ(full.err,
              "solwave: <stdout>: error: cannot write the deck: No space left on device\n");
  }
  const CommandOutcome show = run_shell(kSolwave + " cards show " + kSource + "/decks/fig01.deck");
  EXPECT_EQ(show.status, 0);
  EXPECT_EQ(show.out.rfind("<svg", 0), 0u);
}

}  // namespace
// convert and show never write over the deck they read (a symlink to it
// too), and leave an existing output as it was when the deck is bad.
TEST(CardsCommand, TheOutputIsNeverTheDeckAndABadDeckKeepsAnExistingFile) {
  const std::string deck = temporary("victim.deck");
  ASSERT_EQ(run_shell("cp " + kSource + "/decks/fig01.deck " + deck).status, 0);
  const std::string link = temporary("victim-link.deck");
  ASSERT_EQ(run_shell("ln -sf " + deck + " " + link).status, 0);
  const std::string original = run_shell("cat " + deck).out;
  for (const std::string& args :
       {"convert --to ebcdic " + deck + " -o " + deck, "convert " + deck + " -o " + link,
        "show " + deck + " -o " + deck}) {
    SCOPED_TRACE(args);
    const CommandOutcome o = run_shell(kSolwave + " cards " + args);
    EXPECT_TRUE(fails_saying(o, "is also an input"));
    EXPECT_EQ(run_shell("cat " + deck).out, original);
  }
  const std::string kept = temporary("kept.svg");
  ASSERT_EQ(run_shell("echo keep > " + kept).status, 0);
  const CommandOutcome bad = run_shell(kSolwave + " cards show /bin/true -o " + kept);
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(run_shell("cat " + kept).out, "keep\n");
}

// /dev/zero was taken for an endless deck of blank column-binary cards:
// cards convert never ended, cards show ran out of memory, run said "JV2 =
// 0". Zeros at the head are refused at once by --cards auto; asked for as
// column binary, they stream as cat would, and show draws at most 200.
TEST(CardsCommand, ZerosAreNoDeckUnlessAskedForAsColumnBinary) {
  const std::string refusal =
      "solwave: /dev/zero:1:1: error: the deck begins with 160 zero bytes: not a card of a "
      "deck (as column binary they are a blank card, and no deck of this program begins with "
      "one: its first card holds MASS, DX and T0); --cards column-binary reads them as blank "
      "cards\n";
  for (const std::string command : {"run", "check -q", "cards show", "cards convert"})
    EXPECT_TRUE(
        refused(run_shell("timeout 20 " + kSolwave + " " + command + " /dev/zero"), refusal))
        << command;
  const CommandOutcome streamed = run_shell("timeout 20 " + kSolwave +
                                            " cards convert --cards column-binary /dev/zero | "
                                            "head -c 8100 | wc -c");
  EXPECT_EQ(streamed.out, "8100\n");
  const CommandOutcome shown = run_shell("timeout 20 " + kSolwave +
                                         " cards show --cards column-binary /dev/zero | grep -c "
                                         "'<g class=\"card\"'");
  EXPECT_EQ(shown.out, "200\n");
}

// An EBCDIC deck with a control byte (0x15, EBCDIC's new line) on its first
// card was read as text and failed on '@' (0x40, EBCDIC's blank): it is
// EBCDIC, and the byte is named.
TEST(CardsCommand, AnEbcdicControlByteIsNamedNotTakenForText) {
  const std::string media = temporary("control.ebc");
  convert("--to ebcdic", source_deck("fig06"), media);
  std::string bytes = read_file(media);
  bytes[75] = '\x15';
  {
    std::ofstream out(media, std::ios::binary);
    out << bytes;
  }
  EXPECT_TRUE(refused(run_shell(kSolwave + " run " + media),
                      "solwave: " + media +
                          ": note: read as 80-byte EBCDIC card images (code page 037) (--cards "
                          "ebcdic)\nsolwave: " +
                          media +
                          ":1:76: error: EBCDIC byte 0x15 in column 76 (card code 11-5-9) is no "
                          "character of a deck: code page 037 has no ASCII character for it\n"));
  std::filesystem::remove(media);
}

}  // namespace solwave::test
