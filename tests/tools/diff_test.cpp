// solwave diff on printouts: the gfortran and f2c printouts of every deck
// are the same; changes made by hand to a golden printout are found where
// they were made, with the tolerance, the asterisks, NaN and Infinity
// rules of same_value.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include "support/files.hpp"
#include "tools/printout_diff.hpp"

namespace solwave::tools {
namespace {

const std::string kSource = SOLWAVE_SOURCE_DIR;

using solwave::test::read_file;

struct Diffed {
  bool same;
  std::string report;
};

Diffed diff(const std::string& a, const std::string& b, double tolerance = 0) {
  std::ostringstream report;
  DiffOptions options;
  options.tolerance = tolerance;
  const bool same = diff_printouts(printout::read_printout(a, "a.out"), "a.out",
                                   printout::read_printout(b, "b.out"), "b.out", options, report);
  return {same, report.str()};
}

printout::Value value(printout::Value::Kind kind, double number, std::string text = "") {
  printout::Value v;
  v.kind = kind;
  v.value = number;
  v.text = std::move(text);
  return v;
}

TEST(SameValue, Rules) {
  using V = printout::Value;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(
      same_value(value(V::number, -0.0), value(V::number, 0.0), 0));  // "-0.00000", ".00000"
  EXPECT_FALSE(same_value(value(V::number, 0.5), value(V::number, 0.50001), 0));
  EXPECT_TRUE(same_value(value(V::number, 0.5), value(V::number, 0.50001), 0.00001 + 1e-12));
  EXPECT_TRUE(same_value(value(V::overflow, nan), value(V::overflow, nan), 0));
  EXPECT_FALSE(same_value(value(V::overflow, nan), value(V::number, 1e6), 1e9));
  EXPECT_TRUE(same_value(value(V::nan, nan, "       NaN"), value(V::nan, nan, "      -nan"), 0));
  EXPECT_FALSE(same_value(value(V::nan, nan), value(V::overflow, nan), 0));
  EXPECT_TRUE(same_value(value(V::infinity, inf), value(V::infinity, inf), 0));
  EXPECT_FALSE(same_value(value(V::infinity, inf), value(V::infinity, -inf), 0));
}

TEST(Diff, GfortranAndF2cPrintoutsOfEveryDeckAreTheSame) {
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/golden/gfortran")) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const Diffed d =
        diff(read_file(entry.path().string()), read_file(kSource + "/golden/f2c/" + name));
    EXPECT_TRUE(d.same) << d.report;
    ++decks;
  }
  EXPECT_EQ(decks, 20);
}

TEST(Diff, Figures4And5) {
  // golden/gfortran/fig04.out and fig05.out at TIMESTEP 50, line 21:
  // Y(2) is -0.01620 in one and -0.00237 in the other.
  const Diffed d = diff(read_file(kSource + "/golden/gfortran/fig04.out"),
                        read_file(kSource + "/golden/gfortran/fig05.out"));
  EXPECT_FALSE(d.same);
  EXPECT_NE(d.report.find("run 1 (line 2 of A, line 2 of B): differs\n"
                          "  VELOCITIES: 5 values in A, 6 in B\n"
                          "  VELOCITIES: value 1 is 40. vs 60.\n"),
            std::string::npos)
      << d.report;
  EXPECT_NE(d.report.find("the first at timestep 50, P1 (Y(2)): -0.01620 vs -0.00237\n"),
            std::string::npos)
      << d.report;
  EXPECT_EQ(d.report.substr(d.report.size() - 21), "the printouts differ\n");
}

// golden/gfortran/fig06.out with the first field of one record of its
// TIMESTEP 215 table replaced: record 6 holds Y(51..60).
std::string fig06_with(int record, const std::function<std::string(const std::string&)>& change) {
  std::string text = read_file(kSource + "/golden/gfortran/fig06.out");
  std::size_t line = text.find(" TIMESTEP=   215\n");
  for (int i = 0; i < record; ++i) line = text.find('\n', line) + 1;
  return text.replace(line, 10, change(text.substr(line, 10)));
}

TEST(Diff, OneValueChanged) {
  const std::string golden = read_file(kSource + "/golden/gfortran/fig06.out");
  const std::string changed = fig06_with(6, [](const std::string& field) {
    return fmt::format("{:10.5f}", std::stod(field) + 0.00003);
  });
  // fig06: KMAX 300, IPRINT 5: 61 tables of N = 101 values.
  const Diffed d = diff(golden, changed);
  EXPECT_FALSE(d.same);
  EXPECT_NE(d.report.find("  1 of 6161 values differ; the first at timestep 215, P50 (Y(51)): "),
            std::string::npos)
      << d.report;
  EXPECT_NE(d.report.find("  the largest difference, 0.00003, at timestep 215, P50 (Y(51))"),
            std::string::npos)
      << d.report;
  EXPECT_TRUE(diff(golden, changed, 0.00003 + 1e-9).same);
  EXPECT_FALSE(diff(golden, changed, 0.00002).same);
}

TEST(Diff, AsterisksNanAndInfinity) {
  const std::string golden = read_file(kSource + "/golden/gfortran/fig06.out");
  auto with = [](const char* text) {
    return fig06_with(6, [text](const std::string&) { return std::string(text); });
  };
  EXPECT_TRUE(diff(with("**********"), with("**********")).same);
  EXPECT_TRUE(diff(with("       NaN"), with("      -nan")).same);
  EXPECT_TRUE(diff(with("  Infinity"), with("       inf")).same);
  EXPECT_FALSE(diff(with(" -Infinity"), with("       inf")).same);
  const Diffed overflow = diff(golden, with("**********"), 1e9);
  EXPECT_FALSE(overflow.same);
  EXPECT_NE(overflow.report.find("  1 of them differ in kind (a number, asterisks, NaN, Infinity)"),
            std::string::npos)
      << overflow.report;
  EXPECT_EQ(overflow.report.find("the largest difference"), std::string::npos) << overflow.report;
}

const std::string kRun =
    "     N=   3     TENSION FORMULA= 1\n"
    "     MASS= 0.010     T0= 10.0     ALPHA=  0.000\n"
    "     G=  0.0     EPS= 0.00\n"
    "     DT= 0.00100     DX= 0.020\n"
    " VELOCITIES=   60.\n"
    " VELOCITIES= \n"
    " TIMESTEP=     0\n"
    "   0.00000   0.00000   0.00000\n"
    " TIMESTEP=     5\n"
    "   0.00000   0.29950   0.00000\n";

TEST(Diff, RunsTablesHeadersAndPages) {
  EXPECT_TRUE(diff("1\n" + kRun, "1\n" + kRun).same);
  const Diffed page = diff("1\n" + kRun, kRun);
  EXPECT_NE(page.report.find("  A has a new page before it, B has none\n"), std::string::npos)
      << page.report;
  const Diffed runs = diff(kRun + kRun, kRun);
  EXPECT_FALSE(runs.same);
  EXPECT_NE(runs.report.find("run 2 (line 11 of A): only in A\n"), std::string::npos)
      << runs.report;
  // A table missing: TIMESTEP 5 only in A.
  const std::string short_run = kRun.substr(0, kRun.find(" TIMESTEP=     5"));
  const Diffed tables = diff(kRun, short_run);
  EXPECT_NE(tables.report.find("  1 of the 2 tables of A are not in the other: timestep 5\n"),
            std::string::npos)
      << tables.report;
  std::string eps = kRun;
  eps.replace(eps.find("EPS= 0.00"), 9, "EPS= 0.02");
  const Diffed header = diff(kRun, eps);
  EXPECT_NE(header.report.find("  header: EPS= 0.00 vs 0.02\n"), std::string::npos)
      << header.report;
  EXPECT_TRUE(diff(kRun, eps, 0.02).same);
}

}  // namespace
}  // namespace solwave::tools
