// solwave check: each diagnostic on a deck made to show it, the exit
// status, the listing, and every deck of decks/. The values quoted are
// worked out by the FORMAT rules (X3.9-1978 13.5.9; gfortran's BLANK='NULL'
// and FORTRAN 66's blanks as zeros), not taken from a run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tools/deck_check.hpp"

namespace solwave::tools {
namespace {

struct Checked {
  CheckResult result;
  std::string diagnostics, listing;
};

Checked check(const std::string& deck, fio::BlankMode blank = fio::BlankMode::null) {
  std::istringstream in(deck);
  std::ostringstream listing, diagnostics;
  CheckOptions options;
  options.blank = blank;
  Checked c;
  c.result = check_deck(in, "t.deck", options, listing, diagnostics);
  c.diagnostics = diagnostics.str();
  c.listing = listing.str();
  return c;
}

const std::string kConstants = "       .01        0.        0.       .02       10.\n";
const std::string kString = "  101    1    1\n";
const std::string kTimestep = "      .001        0.    1   10    5\n";
const std::string kVelocities = "    1    3  101\n  60.  50.\n\n";
const std::string kClean = kConstants + kString + kTimestep + kVelocities;

TEST(Check, ACleanDeck) {
  const Checked c = check(kClean);
  EXPECT_EQ(c.diagnostics, "");
  EXPECT_EQ(c.result.status(), 0);
  EXPECT_EQ(c.result.cards, 6);
  EXPECT_EQ(check(kClean, fio::BlankMode::zero).result.status(), 0);
}

TEST(Check, ImpliedDecimalPoint) {
  // F10.5 of "      1000": the digits 1000 scaled by 10^-5 are .01.
  const Checked c = check("      1000        0.        0.       .02       10.\n" + kString +
                          kTimestep + kVelocities);
  EXPECT_EQ(c.diagnostics,
            "t.deck:1:1: warning: MASS \"      1000\" in columns 1-10 has no decimal "
            "point: F10.5 reads it as 0.01, its last 5 digits being decimals; punch the point "
            "where it belongs\n");
  EXPECT_EQ(c.result.status(), 1);
  // A zero is zero either way; F5.0 has no decimals to imply.
  EXPECT_EQ(check("       .01         0        0.       .02       10.\n" + kString + kTimestep +
                  "    1    3  101\n   60   50\n\n")
                .diagnostics,
            "");
}

TEST(Check, BlankModesDisagree) {
  // I5 "1    ": 1 with blanks ignored, 10000 with blanks as zeros; " 1 2 ": 12 and 1020.
  const Checked c =
      check(kConstants + kString + "      .001        0.1       10 1 2 \n" + kVelocities);
  EXPECT_EQ(c.diagnostics,
            "t.deck:3:21: warning: ITEPS \"1    \" in columns 21-25 reads 1 with blanks "
            "ignored (--blank null, gfortran) but 10000 with blanks as zeros (--blank zero, a "
            "FORTRAN 66 card reader); punch it right-justified without inner blanks\n"
            "t.deck:3:31: warning: IPRINT \" 1 2 \" in columns 31-35 reads 12 with blanks "
            "ignored (--blank null, gfortran) but 1020 with blanks as zeros (--blank zero, a "
            "FORTRAN 66 card reader); punch it right-justified without inner blanks\n");
  // Read as zeros, the same two fields, the same two values each way.
  const Checked z =
      check(kConstants + kString + "      .001        0.1       10 1 2 \n" + kVelocities,
            fio::BlankMode::zero);
  EXPECT_EQ(z.diagnostics, c.diagnostics);
  // A short card: JV2 in columns 11-15 holds "1" and the card ends; padded
  // to 80 columns for blanks as zeros it is "1    ", 10000.
  const Checked s = check(kConstants + kString + kTimestep + "    1    3    1\n  60.  50.\n" +
                          std::string(7, '\n'));  // V(1..100): 7 cards
  EXPECT_EQ(s.diagnostics, "");
  const Checked t = check(kConstants + kString + kTimestep + "    1    31\n  60.  50.\n\n");
  EXPECT_NE(t.diagnostics.find("t.deck:4:11: warning: JV2 \"1\" in columns 11-15 reads 1 with "
                               "blanks ignored (--blank null, gfortran) but 10000"),
            std::string::npos)
      << t.diagnostics;
}

TEST(Check, CommaEndsAField) {
  const Checked c = check(kConstants + "101,1,1\n" + kTimestep + kVelocities);
  EXPECT_EQ(c.diagnostics,
            "t.deck:2:4: warning: a comma in column 4 ends N (columns 1-5) early, as "
            "gfortran reads a file; FORTRAN 66 has no such rule: punch the whole field\n"
            "t.deck:2:6: warning: a comma in column 6 ends ITEN (columns 5-9) early, as "
            "gfortran reads a file; FORTRAN 66 has no such rule: punch the whole field\n"
            // IEND starts after the comma, in column 7, and the card ends after its "1".
            "t.deck:2:7: warning: IEND \"1\" in columns 7-11 reads 1 with blanks ignored "
            "(--blank null, gfortran) but 10000 with blanks as zeros (--blank zero, a FORTRAN 66 "
            "card reader); punch it right-justified without inner blanks\n");
}

TEST(Check, TabsNonAsciiAndColumnsPast80) {
  const Checked c = check(kConstants + kString + kTimestep + "    1    3  101\n" +
                          "  60.  50. \xc3\xa9" + std::string(67, ' ') + "X\n\t\n");
  EXPECT_EQ(c.diagnostics,
            "t.deck:5:12: warning: byte 0xc3 in column 12 is not ASCII: a card punch "
            "has no such character, and a UTF-8 character takes more than one column\n"
            "t.deck:5:81: warning: the card goes on past column 80 (to column 81): a "
            "card has 80 columns and no FORMAT reads beyond them\n"
            "t.deck:6:1: warning: a tab in column 1: it is one column, not blanks to a "
            "tab stop, and no number; punch blanks\n");
  EXPECT_EQ(c.result.status(), 1);
}

TEST(Check, CardsAfterTheStop) {
  const Checked one = check(kClean + "  101    1    1\n");
  EXPECT_EQ(one.diagnostics,
            "t.deck:7:1: warning: card 7 is never read: the program stops (STOP) after "
            "card 6\n");
  const Checked three = check(kClean + "\n\n\n");
  EXPECT_EQ(three.diagnostics,
            "t.deck:7:1: warning: cards 7-9 are never read: the program stops (STOP) "
            "after card 6\n");
  EXPECT_EQ(three.result.cards, 9);
}

// A card after the STOP that is no card (here a line longer than a card
// reader takes) is warned of as never read, with the reader's reason, and
// ends the read: it used to escape check's walk and abort the command.
TEST(Check, ACardAfterTheStopThatCannotBeDecoded) {
  const std::string too_long(70000, 'X');
  const Checked c = check(kClean + too_long);
  EXPECT_EQ(c.diagnostics,
            "t.deck:7:65537: warning: card 7 is never read: the program stops (STOP) after "
            "card 6; nor can it be decoded: card 7 is longer than 65536 columns: not a card of a "
            "deck (a card is 80 columns; a FORMAT reads no further)\n");
  EXPECT_EQ(c.result.status(), 1);
  EXPECT_EQ(c.result.cards, 6);
  EXPECT_NE(c.listing.find("\n    7 (not a card that can be decoded)\n      warning: column "
                           "65537: card 7 is never read"),
            std::string::npos)
      << c.listing;
  // After cards that read, the two warnings, each at its card.
  const Checked after = check(kClean + "\n\n" + too_long + "\n  101\n");
  EXPECT_EQ(after.diagnostics,
            "t.deck:7:1: warning: cards 7-8 are never read: the program stops (STOP) after "
            "card 6\n"
            "t.deck:9:65537: warning: card 9 is never read: the program stops (STOP) after "
            "card 6; nor can it be decoded: card 9 is longer than 65536 columns: not a card of a "
            "deck (a card is 80 columns; a FORMAT reads no further)\n");
  EXPECT_EQ(after.result.cards, 8);
  // Before the STOP it is the error that ends the run, listed at its card.
  const Checked before = check(kConstants + kString + too_long);
  EXPECT_EQ(before.result.status(), 2);
  EXPECT_NE(before.listing.find("\n    3 (not a card that can be decoded)\n      error: column "
                                "65537: card 3 is longer"),
            std::string::npos)
      << before.listing;
}

TEST(Check, ValuesTheProgramCannotTake) {
  // N > 510 and JV > 510: warnings (the core runs them).
  const Checked big = check(kConstants + "  600    1    1\n" + kTimestep + "    1  520  101\n" +
                            std::string(34, '\n'));  // V(2..520): 519 values, 33 cards; 1 empty
  EXPECT_EQ(big.diagnostics,
            "t.deck:2:1: warning: N = 600 is more than the 1972 program's DIMENSION 510 "
            "could hold; solwave run runs it all the same\n"
            "t.deck:4:6: warning: JV = 520: READ 1004,(V(I,2),I=2,JV) overruns the 1972 "
            "program's V(510,2); solwave run runs it all the same\n");
  EXPECT_EQ(big.result.status(), 1);
  // ITEN 3, KMAX 0, IPRINT -4.
  const Checked odd =
      check(kConstants + "  101    3    1\n      .001        0.    1    0   -4\n" + kVelocities);
  EXPECT_EQ(odd.diagnostics,
            "t.deck:2:6: warning: ITEN = 3 is neither 1 nor 2: GO TO (99,110),ITEN "
            "falls through to tension formula 1\n"
            "t.deck:3:26: warning: KMAX = 0 is less than 1: IF(K.LT.KMAX) comes after "
            "the step, so the run still takes one step\n"
            "t.deck:3:31: warning: IPRINT = -4 is negative: MOD(K,IPRINT) is 0 every 4 "
            "steps, as for IPRINT = 4\n");
  // DX = 0 and MASS = 0 divide by zero.
  const Checked zero = check("        0.        0.        0.        0.       10.\n" + kString +
                             kTimestep + kVelocities);
  EXPECT_EQ(zero.diagnostics,
            "t.deck:1:31: warning: DX = 0: the program divides by DX (RDX=R(I)/DX, "
            "DYDX=.../DX), so every position after timestep 0 is NaN\n"
            "t.deck:1:1: warning: MASS = 0: the program divides the acceleration by "
            "MASS, so every position after timestep 0 is NaN or infinite\n");
}

TEST(Check, StepGrowthOfTheScheme) {
  // (2.2)-(2.3) on y'' = -y: for small h the largest root of
  // 4z^3 + (3h^2-8)z^2 + (4+2h^2)z - h^2 is 1 + h^4/8 + O(h^6), worked out by
  // hand from z = 1 + a h + b h^2 + ...; at h = 1 the cubic 4z^3 - 5z^2 + 6z - 1
  // has roots 0.1916 and 0.5292 +- 1.0079i (modulus 1.1383), by hand.
  for (double h : {0.01, 0.05, 0.1})
    EXPECT_NEAR(step_growth(h) - 1, h * h * h * h / 8, 0.02 * h * h * h * h);
  EXPECT_NEAR(step_growth(1.0), 1.1383, 1e-3);
  EXPECT_GT(step_growth(0.447), step_growth(0.2));
}

std::string timestep_card(const std::string& dt, const std::string& eps, int kmax) {
  return fmt::format("{:>10}{:>10}    1{:>5}{:>5}\n", dt, eps, kmax, kmax);
}

TEST(Check, StabilityAgreesWithRuns) {
  // Each deck was run (solwave run) and its printout looked at for asterisks
  // and NaN: fig01's velocities at the report's DT = .001 end in asterisks
  // by timestep 3000 and not by 2000; the nonlinear laws at a high velocity
  // blow up in 400 steps where section 3's values do not.
  const std::string fig01 = "    1    7  101\n  60.  50.  40.  30.  20.  10.\n\n";
  const std::string fast = "    1    4  101\n 200. 200. 200.\n\n";
  const std::string slow = "    1    4  101\n  10.  10.  10.\n\n";
  const auto unstable = [&](const std::string& law, const std::string& timestep,
                            const std::string& velocities) {
    return check(kConstants + law + timestep + velocities).diagnostics.find("unstable") !=
           std::string::npos;
  };
  const std::string linear = "  101    1    1\n", law2 = "  101    2    1\n";
  EXPECT_FALSE(unstable(linear, timestep_card(".001", "0.", 400), fig01));   // Figure 1
  EXPECT_FALSE(unstable(linear, timestep_card(".001", "0.", 1000), fig01));  // ran clean
  EXPECT_TRUE(unstable(linear, timestep_card(".001", "0.", 3000), fig01));   // asterisks
  EXPECT_FALSE(unstable(linear, timestep_card(".0005", ".1", 480), fig01));  // Figure 8
  EXPECT_FALSE(unstable(linear, timestep_card(".001", ".02", 400), slow));
  EXPECT_TRUE(unstable(linear, timestep_card(".001", ".02", 400), fast));  // asterisks
  EXPECT_TRUE(unstable(linear, timestep_card(".001", ".5", 400), slow));   // asterisks
  EXPECT_FALSE(unstable(linear, timestep_card(".0005", ".5", 400), slow));
  EXPECT_FALSE(unstable(law2, timestep_card(".001", ".02", 400), slow));
  EXPECT_TRUE(unstable(law2, timestep_card(".001", ".02", 400), fast));  // asterisks
  EXPECT_FALSE(unstable(law2, timestep_card(".0005", ".02", 400), fast));
  // The linear law's message: c = sqrt(20) = 4.472, c*DT/DX = 2.236 at DT = .01.
  EXPECT_NE(check(kConstants + kString + timestep_card(".01", "0.", 10) + kVelocities)
                .diagnostics.find("t.deck:3:1: warning: unstable: with c*DT/DX = 2.236 (c = "
                                  "sqrt(T0*DX/MASS) = 4.472)"),
            std::string::npos);
}

TEST(Check, NonPhysicalValues) {
  const auto diagnostics = [](const std::string& constants, const std::string& timestep) {
    return check(constants + kString + timestep + kVelocities).diagnostics;
  };
  const std::string negative_mass =
      diagnostics("      -.01        0.        0.       .02       10.\n", kTimestep);
  EXPECT_NE(negative_mass.find("t.deck:1:1: warning: MASS = -0.01: a mass is positive; no string "
                               "has it, and the positions it gives mean nothing; solwave run "
                               "runs it all the same"),
            std::string::npos)
      << negative_mass;
  const std::string negative_t0 =
      diagnostics("       .01        0.        0.       .02      -10.\n", kTimestep);
  EXPECT_NE(negative_t0.find("t.deck:1:41: warning: T0 = -10: the reference tension is positive"),
            std::string::npos)
      << negative_t0;
  const std::string nan_mass =
      diagnostics("       NaN        0.        0.       .02       10.\n", kTimestep);
  EXPECT_NE(nan_mass.find("t.deck:1:1: warning: MASS \"       NaN\" in columns 1-10 reads nan"),
            std::string::npos)
      << nan_mass;
  const std::string dt = diagnostics(kConstants, "     -.001        0.    1   10    5\n");
  EXPECT_NE(dt.find("t.deck:3:1: warning: DT = -0.001: the time step is positive"),
            std::string::npos)
      << dt;
  const std::string eps = diagnostics(kConstants, "      .001       -.5    1   10    5\n");
  EXPECT_NE(eps.find("t.deck:3:11: warning: EPS = -0.5: (2.4) takes 0 <= eps <= 1"),
            std::string::npos)
      << eps;
  EXPECT_EQ(check(kClean).result.status(), 0);
}

TEST(Check, SecondVelocityCardOnAnotherN) {
  // N = 31: V(95..100) of the second card are P94..P99, past P30, the right end.
  const Checked short_string = check(kConstants + "   31    1    1\n" + kTimestep +
                                     "    1    1   95\n\n  10.  20.  30.  40.  50.  60.\n");
  EXPECT_NE(short_string.diagnostics.find(
                "t.deck:6:1: warning: the second velocity READ fills V(JV2..100), P94..P99, "
                "whatever N is; on this string of N = 31 (P0..P30) its nonzero velocities go to "
                "P94..P99, all past P30, the fixed right end: they move nothing"),
            std::string::npos)
      << short_string.diagnostics;
  // N = 301: they land in the middle; the right end P300 is far off.
  const Checked long_string = check(kConstants + "  301    1    1\n" + kTimestep +
                                    "    1    1   95\n\n  10.  20.  30.  40.  50.  60.\n");
  EXPECT_NE(long_string.diagnostics.find("go to P94..P99, short of the right end: P100..P299 stay "
                                         "at rest"),
            std::string::npos)
      << long_string.diagnostics;
  // N = 101 is the program's own case; zeros on the card are no velocity.
  EXPECT_EQ(check(kConstants + kString + kTimestep +
                  "    1    1   95\n\n  10.  20.  30.  40.  50.  60.\n")
                .diagnostics,
            "");
  EXPECT_EQ(check(kConstants + "   31    1    1\n" + kTimestep + "    1    1   99\n\n   0.   0.\n")
                .diagnostics,
            "");
}

// The listing's work grows with the deck, not with its square: a chained
// deck of 8 times the runs visits at most 9 times the items (the quadratic
// listing visited every card for each statement and every diagnostic for
// each card, 64 times).
TEST(Check, ListingIsLinear) {
  const auto chained = [](int runs) {
    std::string deck = kConstants + kString + kTimestep;
    for (int i = 0; i < runs; ++i)
      deck += (i + 1 < runs ? "    0" : "    1") + std::string("    3  101\n  60.  50.\n\n");
    return deck;
  };
  const Checked one = check(chained(500)), eight = check(chained(4000));
  EXPECT_EQ(eight.result.cards, 3 + 3 * 4000);
  EXPECT_GT(one.result.listing_visits, 0u);
  EXPECT_LE(eight.result.listing_visits, 9 * one.result.listing_visits);
  EXPECT_LE(eight.result.listing_visits, 4u * (eight.listing.size() / 40));
}

TEST(Check, ErrorsEndTheCheck) {
  // JV2 = 0: V(0,2) does not exist; solwave run stops there too.
  const Checked jv2 = check(kConstants + kString + kTimestep + "    1    3    0\n  60.  50.\n");
  EXPECT_EQ(jv2.diagnostics,
            "t.deck:4:11: error: JV2 = 0: READ 1004,(V(I,2),I=JV2,100) would store "
            "V(0,2), outside the velocity array, whose first index is 1\n");
  EXPECT_EQ(jv2.result.status(), 2);
  // IPRINT = 0: MOD(K,0) after the velocities are read.
  const Checked iprint =
      check(kConstants + kString + "      .001        0.    1   10    0\n" + kVelocities);
  EXPECT_EQ(iprint.diagnostics,
            "t.deck:3:31: error: IPRINT = 0: MOD(K,IPRINT) divides by zero after "
            "timestep 1, where the 1972 program dies; IPRINT must not be 0\n");
  EXPECT_EQ(iprint.result.status(), 2);
  // A letter in an I field; the end of the deck.
  const Checked letter = check(kConstants + "  1O1    1    1\n");
  EXPECT_EQ(letter.result.status(), 2);
  EXPECT_NE(letter.diagnostics.find("t.deck:2:4: error: bad integer \"1O1\" in columns "
                                    "1-5 read as N by FORMAT 1001 (16I5)"),
            std::string::npos)
      << letter.diagnostics;
  const Checked end = check(kConstants + kString);
  EXPECT_EQ(end.diagnostics,
            "t.deck:3:1: error: end of deck: READ 1002 needs a card for DT; FORMAT 1002 "
            "is (2F10.5,3I5)\n");
  EXPECT_EQ(end.result.status(), 2);
  // Warnings before the error are kept; the status is the error's.
  const Checked both = check("      1000        0.        0.       .02       10.\n" + kString);
  EXPECT_EQ(both.result.warnings, 1);
  EXPECT_EQ(both.result.errors, 1);
  EXPECT_EQ(both.result.status(), 2);
}

TEST(Check, Listing) {
  const Checked c = check("      1000        0.        0.       .02       10.\n" + kString +
                          kTimestep + kVelocities);
  const std::string ruler =
      "      ----+----1----+----2----+----3----+----4----+----5----+----6----+----7----+----8\n";
  EXPECT_EQ(
      c.listing,
      "t.deck: 6 cards, blanks in numeric fields ignored (--blank null)\n"
      "\n"
      "READ 1003,MASS,G,ALPHA,DX,T0   FORMAT (8F10.5)\n" +
          ruler +
          "    1       1000        0.        0.       .02       10.\n"
          "      MASS      F10.5  columns  1-10  \"      1000\"  0.01\n"
          "      G         F10.5  columns 11-20  \"        0.\"  0\n"
          "      ALPHA     F10.5  columns 21-30  \"        0.\"  0\n"
          "      DX        F10.5  columns 31-40  \"       .02\"  0.02\n"
          "      T0        F10.5  columns 41-50  \"       10.\"  10\n"
          "      warning: column 1: MASS \"      1000\" in columns 1-10 has no decimal point: "
          "F10.5 reads it as 0.01, its last 5 digits being decimals; punch the point where "
          "it belongs\n"
          "\n"
          "READ 1001,N,ITEN,IEND   FORMAT (16I5)\n" +
          ruler +
          "    2   101    1    1\n"
          "      N         I5     columns  1-5   \"  101\"  101\n"
          "      ITEN      I5     columns  6-10  \"    1\"  1\n"
          "      IEND      I5     columns 11-15  \"    1\"  1\n"
          "\n"
          "READ 1002,DT,EPS,ITEPS,KMAX,IPRINT   FORMAT (2F10.5,3I5)\n" +
          ruler +
          "    3       .001        0.    1   10    5\n"
          "      DT        F10.5  columns  1-10  \"      .001\"  0.001\n"
          "      EPS       F10.5  columns 11-20  \"        0.\"  0\n"
          "      ITEPS     I5     columns 21-25  \"    1\"  1\n"
          "      KMAX      I5     columns 26-30  \"   10\"  10\n"
          "      IPRINT    I5     columns 31-35  \"    5\"  5\n"
          "\n"
          "READ 1001,IV,JV,JV2   FORMAT (16I5)\n" +
          ruler +
          "    4     1    3  101\n"
          "      IV        I5     columns  1-5   \"    1\"  1\n"
          "      JV        I5     columns  6-10  \"    3\"  3\n"
          "      JV2       I5     columns 11-15  \"  101\"  101\n"
          "\n"
          "READ 1004,(V(I,2),I=2,JV) with JV = 3   FORMAT (16F5.0)\n" +
          ruler +
          "    5   60.  50.\n"
          "      V(2,2)    F5.0   columns  1-5   \"  60.\"  60\n"
          "      V(3,2)    F5.0   columns  6-10  \"  50.\"  50\n"
          "\n"
          "READ 1004,(V(I,2),I=JV2,100) with JV2 = 101   FORMAT (16F5.0)\n" +
          ruler +
          "    6 \n"
          "      (no item: a READ with an empty list still takes a card)\n"
          "\n"
          "0 errors, 1 warning\n");
}

TEST(Check, EveryDeckOfDecks) {
  // What each deck of decks/ is made to show (decks/README.md), and nothing else.
  const std::string source = SOLWAVE_SOURCE_DIR;
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source + "/decks")) {
    if (entry.path().extension() != ".deck") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const Checked c = check(text.str());
    ++decks;
    EXPECT_EQ(c.result.errors, 0) << c.diagnostics;
    int expected = 0;
    if (name == "implied-decimals") expected = 5;  // MASS, DX, T0, DT, EPS (zeros read as zeros)
    if (name == "commas") expected = 20;           // 17 commas; 3 fields cut by the card's end
    if (name == "iten-fallthrough") expected = 2;  // ITEN = 0 and 3
    // KMAX = 0, IPRINT = -4; a second velocity card on N = 11.
    if (name == "kmax-iprint") expected = 3;
    if (name == "chain-iend") expected = 1;  // a second velocity card on N = 21
    if (name == "unstable") expected = 1;    // the Courant number
    // N = 1, 0, -2; second velocity cards on N = 3, 20 and 150.
    if (name == "edges") expected = 6;
    EXPECT_EQ(c.result.warnings, expected) << c.diagnostics;
  }
  EXPECT_EQ(decks, 20);
}

// Damaged decks: check reports, it never throws or crashes.
TEST(Check, DamagedDecks) {
  std::ifstream in(std::string(SOLWAVE_SOURCE_DIR) + "/decks/edges.deck", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string original = text.str();
  std::mt19937 random(1972);
  const std::string alphabet = " 0123456789.,-+eE\t\n\r\x80O";
  int statuses[3] = {0, 0, 0};
  for (int i = 0; i < 1000; ++i) {
    std::string deck = original;
    const std::size_t at = random() % deck.size();
    switch (i % 4) {
      case 0: deck.resize(at); break;
      case 1: deck[at] = alphabet[random() % alphabet.size()]; break;
      case 2: deck.insert(at, 1, alphabet[random() % alphabet.size()]); break;
      default: deck.erase(at, 1 + random() % 20); break;
    }
    for (fio::BlankMode blank : {fio::BlankMode::null, fio::BlankMode::zero}) {
      const Checked c = check(deck, blank);
      ASSERT_GE(c.result.status(), 0);
      ASSERT_LE(c.result.status(), 2);
      ++statuses[c.result.status()];
      EXPECT_EQ(c.result.errors + c.result.warnings == 0, c.diagnostics.empty());
    }
  }
  EXPECT_GT(statuses[1], 50);
  EXPECT_GT(statuses[2], 50);
}

}  // namespace
}  // namespace solwave::tools
