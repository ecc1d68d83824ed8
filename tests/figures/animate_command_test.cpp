// `solwave animate` through the binary: what it makes of the report's
// decks, and its messages and exit status for what it cannot animate.
#include <algorithm>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/command.hpp"
#include "support/sanitized.hpp"

namespace {

const std::string kSolwave = SOLWAVE_BINARY;
const std::string kDecks = std::string(SOLWAVE_SOURCE_DIR) + "/decks/";

solwave::test::CommandOutcome animate(const std::string& args) {
  return solwave::test::run_shell(kSolwave + " animate " + args);
}

TEST(AnimateCommand, Figure6IsOnePageOfSixtyOneFrames) {
  const auto r = animate(kDecks + "fig06.deck");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(r.out.find("[215,\"0.215\"]"), std::string::npos);
  EXPECT_NE(r.out.find("\"marks\":[195,215,220,225,230,245,255,300]"), std::string::npos);
  EXPECT_NE(r.out.find("\"marksLabel\":\"Figure 6\""), std::string::npos);
}

TEST(AnimateCommand, APrintoutGivesTheDecksFrames) {
  const std::string golden = std::string(SOLWAVE_SOURCE_DIR) + "/golden/gfortran/fig06.out";
  const auto deck = animate("--particles 25:75 " + kDecks + "fig06.deck");
  const auto printout = animate("--particles 25:75 " + golden);
  ASSERT_EQ(printout.status, 0) << printout.err;
  // The same frames at the same x. The heights differ by the printout's
  // rounding to F10.5 (a deck gives the REALs themselves), and the title
  // (file name) and marks (a printout is no figure's deck) may differ too.
  auto between = [](const std::string& page, const std::string& key, const std::string& end) {
    const std::size_t at = page.find(key);
    return at == std::string::npos ? std::string() : page.substr(at, page.find(end, at) - at);
  };
  EXPECT_NE(between(deck.out, "\"frames\":", "]]"), "");
  EXPECT_EQ(between(deck.out, "\"frames\":", "]]"), between(printout.out, "\"frames\":", "]]"));
  // x: as many particles; a deck's are the program's REAL X(I) = (I-1)*DX,
  // a printout's i times its printed DX, the same to the REAL's precision.
  const std::string deck_x = between(deck.out, "\"x\":", "]");
  const std::string printout_x = between(printout.out, "\"x\":", "]");
  EXPECT_NE(deck_x, "");
  EXPECT_EQ(std::count(deck_x.begin(), deck_x.end(), ','), 50);
  EXPECT_EQ(std::count(printout_x.begin(), printout_x.end(), ','), 50);
}

TEST(AnimateCommand, OverlayPlaysBothRunsOfFigure4) {
  const auto r = animate("--overlay " + kDecks + "fig04.deck");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"stroke\":\"solid\""), std::string::npos);
  EXPECT_NE(r.out.find("\"stroke\":\"dotted\""), std::string::npos);
  const auto second = animate("--run 2 " + kDecks + "fig04.deck");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.out.find("run 2: EPS = 0\""), std::string::npos);
}

TEST(AnimateCommand, TimestepsAndParticlesChooseTheFrames) {
  const auto r = animate("--timesteps 210,215 --particles 40:60 --fps 25 " + kDecks + "fig06.deck");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"frames\":[[210,\"0.21\"],[215,\"0.215\"]]"), std::string::npos);
  // P40's x is the program's REAL X(41) = 40 * DX, DX the REAL .02.
  EXPECT_NE(r.out.find(fmt::format("\"x\":[{},", 40.0f * 0.02f)), std::string::npos);
  EXPECT_NE(r.out.find("\"fps\":25"), std::string::npos);
}

TEST(AnimateCommand, WhatItCannotAnimateIsAMessageAndStatus2) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--run 3 " + kDecks + "fig06.deck", "fig06.deck: error: the input has 1 run, not run 3"},
      {"--timesteps 7 " + kDecks + "fig06.deck", "error: run 1 did not print timestep 7"},
      {"--particles 90:120 " + kDecks + "fig06.deck",
       "error: run 1 has particles P0 to P100, not P90 to P120"},
      {kDecks + "no-such.deck", "no-such.deck:0:0: error: cannot open the deck"},
      {kDecks, "error:"},
      {"/dev/null", "error:"},
      {"--fps 0 " + kDecks + "fig06.deck",
       "\"0\" is not allowed: a frame rate is a whole number from 1 to 240"},
      {"--run 0 " + kDecks + "fig06.deck", "a run number is a whole number from 1"},
      {"--run 1 --overlay " + kDecks + "fig04.deck", "error:"},
  };
  for (const Case& c : cases) {
    const auto r = animate(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("solwave: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
}

TEST(AnimateCommand, AFullDiskIsAMessageAndStatus2) {
  const auto r = animate(kDecks + "fig06.deck > /dev/full");
  EXPECT_TRUE(
      fails_saying(r, "solwave: <stdout>: error: cannot write the page: No space left on device"));
  const auto file = animate("-o /dev/full " + kDecks + "fig06.deck");
  EXPECT_TRUE(fails_saying(file, "solwave: /dev/full: error: cannot write"));
}

TEST(AnimateCommand, BinaryInputIsAMessageNotACrash) {
  const auto r = animate("/bin/true");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("solwave: /bin/true:", 0), 0u) << r.err;
  const auto zero = solwave::test::run_shell("head -c 100000 /dev/zero | " + kSolwave + " animate");
  EXPECT_EQ(zero.status, 2) << zero.err;
  EXPECT_EQ(zero.err.rfind("solwave: <stdin>:", 0), 0u) << zero.err;
}

// A deck of Figure 1's string on N particles, printing every timestep to
// KMAX, written to the test's temporary directory.
std::string long_deck(const std::string& name, int n, int kmax, const char* dt = ".001") {
  const std::string path = testing::TempDir() + "animate-" + name + ".deck";
  std::FILE* f = std::fopen(path.c_str(), "w");
  fmt::print(f,
             "       .01        0.        0.       .02       10.\n{:5d}    1    1\n"
             "{:>10}       .02    1{:5d}    1\n    1    7  101\n"
             "  60.  50.  40.  30.  20.  10.\n\n",
             n, dt, kmax);
  std::fclose(f);
  return path;
}

TEST(AnimateCommand, ThePageIsBoundedWhateverTheRunPrints) {
  // 10,001 timesteps of 2,000 particles: 20 million positions, a page of
  // 53 MB before; now every second timestep, under the bound, and said.
  const auto r = animate(long_deck("bounded", 2000, 10000));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LT(r.out.size(), 24u << 20);
  EXPECT_NE(r.out.find("every second printed timestep is played, 5001 of 10001"),
            std::string::npos);
  EXPECT_NE(r.out.find("[10000,\"10\"]"), std::string::npos);
  EXPECT_EQ(r.out.find("[9999,"), std::string::npos);
}

TEST(AnimateCommand, ChosenTimestepsAreAllItKeeps) {
  // 20,001 timesteps of 2,000 particles, two of them played: held whole,
  // they took 320 MB; under a limit of 150 MB of address space now.
  const std::string deck = long_deck("chosen", 2000, 20000);
  // ASan's shadow does not fit an address-space limit: there it runs without.
  const std::string limit = solwave::test::sanitized() ? "" : "prlimit --as=150000000 ";
  const auto r = solwave::test::run_shell(limit + kSolwave + " animate --timesteps 0,100 " + deck);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"frames\":[[0,\"0\"],[100,\"0.1\"]]"), std::string::npos);
  // --every K plays every K-th, and says so.
  const auto every = animate("--every 100 " + long_deck("every", 101, 1000));
  ASSERT_EQ(every.status, 0) << every.err;
  EXPECT_NE(every.out.find("every 100th printed timestep is played, 11 of 1001"),
            std::string::npos);
  if (solwave::test::sanitized())
    GTEST_SKIP() << "the 150 MB address-space limit is not checked: ASan's shadow does not fit it";
}

TEST(AnimateCommand, ATimestepListedTwiceIsOneFrame) {
  const auto r = animate("--timesteps 0,0,5,0 " + kDecks + "fig06.deck");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"frames\":[[0,\"0\"],[5,\"0.005\"]]"), std::string::npos);
}

TEST(AnimateCommand, ABlowUpIsWarnedOfAsPlotWarnsOfIt) {
  const auto r = animate(kDecks + "unstable.deck");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto plot = solwave::test::run_shell(kSolwave + " plot " + kDecks + "unstable.deck");
  EXPECT_NE(r.err.find(": warning: run 1 blows up at timestep "), std::string::npos) << r.err;
  EXPECT_EQ(r.err, plot.err);
}

TEST(AnimateCommand, ACsvTableOfDoublesIsDrawnAndItsUnknownsSaid) {
  // Velocities 100 to 400 in double precision: values far beyond a REAL's
  // range before the run blows up, which the page held as null.
  const std::string deck = testing::TempDir() + "animate-double.deck";
  const std::string csv = testing::TempDir() + "animate-double.csv";
  std::FILE* f = std::fopen(deck.c_str(), "w");
  fmt::print(f,
             "       .01        0.        0.       .02       10.\n  101    1    1\n"
             "      .001       .02    1  300    5\n    1    7  101\n"
             " 400. 300. 200. 100. 100. 100.\n\n");
  std::fclose(f);
  ASSERT_EQ(std::system((kSolwave + " run --precision double --format csv " + deck + " > " + csv +
                         " 2>/dev/null")
                            .c_str()),
            0);
  const auto r = animate(csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string data = r.out.substr(0, r.out.find("<script>"));
  EXPECT_EQ(data.find("null"), std::string::npos);  // an amplitude, a step of no number
  EXPECT_NE(data.find("\"amplitude\":1.1342870158898158e+184"), std::string::npos);
  EXPECT_NE(r.out.find("EPS unknown, MASS unknown (a CSV table carries N, DX and DT only)"),
            std::string::npos);
  EXPECT_EQ(data.find("nan"), std::string::npos);
  const auto plot = solwave::test::run_shell(kSolwave + " plot " + csv);
  EXPECT_EQ(plot.status, 0) << plot.err;
  EXPECT_NE(plot.out.find("eps unknown, dt = 0.001"), std::string::npos);
  EXPECT_EQ(plot.out.find("nan"), std::string::npos);
  const auto analyze = solwave::test::run_shell(kSolwave + " analyze " + csv);
  EXPECT_NE(analyze.out.find("run 1: N = 101, eps unknown, dt = 0.001, dx = 0.02"),
            std::string::npos)
      << analyze.out;
}

TEST(AnimateCommand, AFigureIsNamedByItsParametersNotItsFileName) {
  // Figure 1's deck under Figure 6's name is no Figure 6; a printout of
  // Figure 6's deck is.
  const std::string fake = testing::TempDir() + "fig06.deck";
  ASSERT_EQ(std::system(("cp " + kDecks + "fig01.deck " + fake).c_str()), 0);
  const auto r = animate(fake);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"marksLabel\":\"Figure 1\""), std::string::npos);
  EXPECT_EQ(r.out.find("Figure 6"), std::string::npos);
  const auto printout = animate(std::string(SOLWAVE_SOURCE_DIR) + "/golden/gfortran/fig06.out");
  EXPECT_NE(printout.out.find("\"marksLabel\":\"Figure 6\""), std::string::npos);
}

}  // namespace
