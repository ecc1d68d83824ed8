// `solwave plot` and `solwave analyze` as a user runs them, and the
// checked-in docs/figures/ against what the current build draws and
// measures (docs/figures/regenerate.sh remakes them; this never runs it).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "helpers.hpp"
#include "support/command.hpp"

namespace solwave::analysis::test {
namespace {

const std::string kSolwave = SOLWAVE_BINARY;

using solwave::test::run_shell;
using Outcome = solwave::test::CommandOutcome;

using solwave::test::solwave;

TEST(Commands, CheckedInFiguresAreWhatTheBuildDraws) {
  for (int n = 1; n <= 9; ++n) {
    const std::string name = fmt::format("fig{:02}", n);
    SCOPED_TRACE(name);
    const Outcome svg = solwave(fmt::format("plot --figure {} {}", n, deck_path(name)));
    ASSERT_EQ(svg.status, 0) << svg.err;
    EXPECT_EQ(svg.err, "");
    EXPECT_TRUE(svg.out == read_file(kSource + "/docs/figures/" + name + ".svg"))
        << "docs/figures/" << name << ".svg is stale: run docs/figures/regenerate.sh";
    const Outcome text = solwave(fmt::format("analyze --figure {} {}", n, deck_path(name)));
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_TRUE(text.out == read_file(kSource + "/docs/figures/" + name + ".txt"))
        << "docs/figures/" << name << ".txt is stale: run docs/figures/regenerate.sh";
  }
}

// A deck and its printout draw the same figure to the printing's rounding
// (svg_test's ADeckAndItsPrintoutsDrawTheSameFigure); here: standard input
// reads either kind as the file does, and a printout's DX, printed to F5.3,
// is said to be coarse unless --dx gives it.
TEST(Commands, PlotFromStandardInputAndTheCoarseDxOfAPrintout) {
  const Outcome deck = solwave("plot --figure 6 " + deck_path("fig06"));
  const Outcome printout = solwave("plot --figure 6 " + golden_path("f2c", "fig06"));
  ASSERT_EQ(deck.status, 0) << deck.err;
  ASSERT_EQ(printout.status, 0) << printout.err;
  EXPECT_EQ(deck.err, "");
  EXPECT_NE(printout.err.find("warning: run 1: DX = 0.020 is as the header prints it (F5.3); if "
                              "the deck's has more digits, x of P75 may be off by up to 0.0375"),
            std::string::npos)
      << printout.err;
  const Outcome given = solwave("plot --figure 6 --dx .02 " + golden_path("f2c", "fig06"));
  EXPECT_EQ(given.status, 0);
  EXPECT_EQ(given.err, "");
  EXPECT_TRUE(solwave("plot --figure 6 < " + deck_path("fig06")).out == deck.out);
  EXPECT_TRUE(solwave("plot --figure 6 - < " + golden_path("f2c", "fig06")).out == printout.out);
}

TEST(Commands, PlotOptionsAndOutputFile) {
  const std::string path = testing::TempDir() + "solwave-plot-test.svg";
  const Outcome o =
      solwave("plot --timesteps 15,100 --particles 0:50 -o " + path + " " + deck_path("fig01"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, "");
  const std::string svg = read_file(path);
  unlink(path.c_str());
  EXPECT_NE(svg.find(">t100</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">t200</text>"), std::string::npos);
}

TEST(Commands, AnalyzeFindsFigure6sMergeAndSeparation) {
  const Outcome o = solwave("analyze --figure 6 " + deck_path("fig06"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("  t215: merge: waves 1 and 2 of t195 are one wave"), std::string::npos);
  EXPECT_NE(o.out.find("  t230: separation: wave 1 of t225 is waves 1 and 2"), std::string::npos);
  const Outcome csv = solwave("analyze --format csv --run 1 " + golden_path("gfortran", "fig06"));
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_NE(csv.out.find("\n1,200,0.2,,1,crest,46,"), std::string::npos);
  EXPECT_NE(csv.out.find(",merge,1+2\n"), std::string::npos);
}

TEST(Commands, AFigureAskedOfAnotherFiguresRunIsWarnedOf) {
  // Figure 6's deck is no Figure 7 (the right-end velocities differ): both
  // commands say so, and which figure the run is.
  for (const char* command : {"plot", "analyze"}) {
    const Outcome o = solwave(std::string(command) + " --figure 7 " + deck_path("fig06"));
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("warning: figure 7's velocities are 60 50 40 30 20 10 10 0 0 10 20 30 "
                         "40; run 1 of the input has 60 50 40 30 20 10 10 20 30 40 0 50 60: it is "
                         "not the figure's run (it is figure 6's run)"),
              std::string::npos)
        << command << ": " << o.err;
  }
  EXPECT_EQ(solwave("plot --figure 6 " + deck_path("fig06")).err, "");
}

TEST(Commands, ExactValuesAreNotCalledPrinted) {
  const Outcome deck = solwave("plot --timesteps 15 " + deck_path("fig01"));
  EXPECT_NE(deck.out.find("; y exact, as the run computed it"), std::string::npos);
  const Outcome printout = solwave("plot --timesteps 15 " + golden_path("gfortran", "fig01"));
  EXPECT_NE(printout.out.find("; y as printed"), std::string::npos);
}

TEST(Commands, AnalyzeReadsTheEnergyColumnOfACsvTable) {
  const Outcome o = run_shell(kSolwave + " run --format csv --energy " + deck_path("fig06") +
                              " | " + kSolwave + " analyze --format csv --timesteps 0,215");
  ASSERT_EQ(o.status, 0) << o.err;
  const Outcome deck = solwave("analyze --format csv --timesteps 0,215 " + deck_path("fig06"));
  // The same energies as the deck's, to the CSV's shortest decimals.
  auto energy_of = [](const std::string& csv, const std::string& row) {
    const std::size_t at = csv.find(row);
    if (at == std::string::npos) return std::string("(none)");
    const std::size_t start = at + row.size();
    return csv.substr(start, csv.find(',', start) - start);
  };
  const std::string e215 = energy_of(o.out, "\n1,215,0.215,");
  EXPECT_NE(e215, "");
  EXPECT_NE(e215, "(none)");
  EXPECT_NEAR(std::stod(e215), std::stod(energy_of(deck.out, "\n1,215,0.215,")), 1e-3);
}

TEST(Commands, ErrorsNameTheInputAndExit2) {
  Outcome o = solwave("plot --figure 8 " + deck_path("fig06"));
  EXPECT_TRUE(
      refused(o, "solwave: " + deck_path("fig06") + ": error: run 1 did not print timestep 350\n"));

  o = solwave("analyze /nonexistent/deck");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err,
            "solwave: /nonexistent/deck:0:0: error: cannot open the deck: No such file or "
            "directory\n");

  o = solwave("plot --figure 10 " + deck_path("fig06"));
  EXPECT_EQ(o.status, 2);
  o = solwave("plot --figure 6 --timesteps 15 " + deck_path("fig06"));
  EXPECT_EQ(o.status, 2);
  o = solwave("analyze --format pdf " + deck_path("fig06"));
  EXPECT_EQ(o.status, 2);

  // A bad card: the core's message.
  o = solwave("analyze < " + kSource + "/decks/README.md");
  EXPECT_EQ(o.status, 2);
  EXPECT_TRUE(o.err.starts_with("solwave: <stdin>:")) << o.err;

  // A plot of another figure's deck says what differs.
  o = solwave("plot --figure 6 " + deck_path("fig01"));
  EXPECT_EQ(o.status, 0);
  EXPECT_EQ(o.err, "solwave: " + deck_path("fig01") +
                       ": warning: figure 6 is eps = 0.02, dt = 0.001; run 1 of the input has "
                       "eps = 0, dt = 0.001 (it is figure 1's run)\n");
}

}  // namespace
}  // namespace solwave::analysis::test
