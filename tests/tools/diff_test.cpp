// solwave diff on printouts: the gfortran and f2c printouts of every deck
// are the same; changes made by hand to a golden printout are found where
// they were made, with the tolerance, the asterisks, NaN and Infinity
// rules of same_value.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <string>

#include "support/command.hpp"
#include "support/files.hpp"
#include "support/sanitized.hpp"
#include "tools/printout_diff.hpp"
#include "support/missing_tool.hpp"

namespace solwave::tools {
namespace {

const std::string kSource = SOLWAVE_SOURCE_DIR;

using solwave::test::read_file;

struct Diffed {
  bool same;
  std::string report;
};

Diffed diff_with(const std::string& a, const std::string& b, const DiffOptions& options) {
  std::ostringstream report;
  std::istringstream ia(a), ib(b);
  printout::PrintoutStream sa(ia, "a.out"), sb(ib, "b.out");
  const bool same = diff_printouts(sa, sb, options, report);
  return {same, report.str()};
}

Diffed diff(const std::string& a, const std::string& b, double tolerance = 0) {
  DiffOptions options;
  options.tolerance = tolerance;
  return diff_with(a, b, options);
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

// Every plain value of a printout moved by one unit of its last digit,
// up or down by turns.
std::string every_value_moved(const std::string& text, long& moved) {
  std::istringstream in(text);
  std::string out;
  moved = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.size() % 10 == 0 && !line.empty() && line.find('=') == std::string::npos) {
      for (std::size_t f = 0; f < line.size(); f += 10) {
        const std::string field = line.substr(f, 10);
        if (field[4] != '.' || field.find_first_not_of(" -0123456789.") != std::string::npos)
          continue;
        // As integers of 10^-5, so that the field is exactly one unit off.
        long units = std::lround(std::stod(field) * 1e5);
        units += moved++ % 2 ? 1 : -1;
        line.replace(f, 10, fmt::format("{:10.5f}", static_cast<double>(units) / 1e5));
      }
    }
    out += line + '\n';
  }
  return out;
}

TEST(Diff, ToleranceComparesThePrintedDecimalsExactly) {
  // 0.23311 - 0.23310 is 0.00001 exactly as printed, though not as the
  // doubles nearest to them: within --tol 0.00001, every one of them.
  const std::string golden = read_file(kSource + "/golden/gfortran/fig06.out");
  long moved = 0;
  const std::string changed = every_value_moved(golden, moved);
  ASSERT_GT(moved, 6000);
  const Diffed exact = diff(golden, changed);
  EXPECT_NE(exact.report.find(fmt::format("  {} of 6161 values differ; ", moved)),
            std::string::npos)
      << exact.report;
  EXPECT_NE(exact.report.find("  the largest difference, 0.00001, "), std::string::npos)
      << exact.report;
  const Diffed within = diff(golden, changed, 0.00001);
  EXPECT_TRUE(within.same) << within.report;
  EXPECT_NE(within.report.find("the same printout (tolerance 0.00001)"), std::string::npos)
      << within.report;
  const Diffed under = diff(golden, changed, 0.0000099);
  EXPECT_FALSE(under.same);
  EXPECT_NE(under.report.find(
                fmt::format("  {} of 6161 values differ by more than 0.0000099; ", moved)),
            std::string::npos)
      << under.report;
}

TEST(Diff, TheToleranceAndTheDifferenceAreDecimals) {
  const Tolerance t(0.00001);
  EXPECT_EQ(t.text(), "0.00001");
  EXPECT_TRUE(t.holds(0.23311, 0.23310));
  EXPECT_TRUE(t.holds(-0.00001, 0.0));
  EXPECT_FALSE(t.holds(0.23312, 0.23310));
  EXPECT_FALSE(Tolerance(0.0000099).holds(0.23311, 0.23310));
  // Exact values of a CSV table, with more digits than F10.5.
  EXPECT_TRUE(Tolerance(1e-9).holds(0.105000004, 0.105000003));
  EXPECT_FALSE(Tolerance(1e-9).holds(0.105000004, 0.1050000029));
  EXPECT_TRUE(Tolerance(1e31).holds(3.4028235e+38, 3.4028234e+38));  // a REAL's range
  EXPECT_FALSE(Tolerance(9.999e30).holds(3.4028235e+38, 3.4028234e+38));
  EXPECT_EQ(difference_text(0.105, 0.06552), "0.03948");  // not 0.03947999999999999
  EXPECT_EQ(difference_text(0.5, 0.50001, 5), "0.00001");
  EXPECT_EQ(difference_text(1.5, 0.5, 5), "1.00000");
  EXPECT_EQ(difference_text(1e20, 0), "100000000000000000000");
  EXPECT_EQ(Decimal(-0.0).text(), "0");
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


// --- streaming diff: runs chosen, every difference, cut and overflowed ------

std::string golden(const std::string& dialect, const std::string& name) {
  return kSource + "/golden/" + dialect + "/" + name + ".out";
}

TEST(Diff, RunAOfOneAgainstRunBOfTheOther) {
  // decks/all.deck's run 8 is decks/fig06.deck's only run (decks/README.md).
  DiffOptions options;
  options.run_a = 8;
  options.run_b = 1;
  const Diffed d =
      diff_with(read_file(golden("gfortran", "all")), read_file(golden("f2c", "fig06")), options);
  EXPECT_TRUE(d.same) << d.report;
  EXPECT_NE(d.report.find("run 8 of A and run 1 of B: the same (61 tables)\n"), std::string::npos)
      << d.report;
  options.run_b = 2;
  EXPECT_THROW(diff_with(read_file(golden("gfortran", "all")), read_file(golden("f2c", "fig06")),
                         options),
               DiffError);
  // --run R: run 7 of all.deck is another figure's than fig06's.
  options.run_a = options.run_b = 1;
  EXPECT_FALSE(diff_with(read_file(golden("gfortran", "fig05")),
                         read_file(golden("gfortran", "fig06")), options)
                   .same);
}

TEST(Diff, AllListsEveryDifferenceAndCsvHoldsThem) {
  const std::string golden_text = read_file(kSource + "/golden/gfortran/fig06.out");
  std::string changed = fig06_with(6, [](const std::string& field) {
    return fmt::format("{:10.5f}", std::stod(field) + 0.5);
  });
  changed = [&] {  // and a second value, in another table
    std::string text = changed;
    const std::size_t line = text.find(" TIMESTEP=   300\n") + 17;
    return text.replace(line + 10, 10, "       NaN");
  }();
  std::ostringstream csv;
  DiffOptions options;
  options.all = true;
  options.csv = &csv;
  const Diffed d = diff_with(golden_text, changed, options);
  EXPECT_FALSE(d.same);
  const std::string y51 =
      golden_text.substr(golden_text.find(" TIMESTEP=   215\n") + 17 + 5 * 101, 10);
  EXPECT_NE(d.report.find(
                fmt::format("  difference: run 1, timestep 215, P50 (Y(51)): {} vs {:.5f}\n",
                            y51.substr(y51.find_first_not_of(' ')), std::stod(y51) + 0.5)),
            std::string::npos)
      << d.report;
  EXPECT_NE(d.report.find("  difference: run 1, timestep 300, P1 (Y(2)): "), std::string::npos)
      << d.report;
  EXPECT_NE(d.report.find("  2 of 6161 values differ"), std::string::npos) << d.report;
  std::istringstream rows(csv.str());
  std::vector<std::string> lines;
  for (std::string line; std::getline(rows, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u) << csv.str();
  EXPECT_EQ(lines[0].substr(0, 14), "1,1,44,215,50,");
  EXPECT_EQ(lines[1].substr(0, 13), "1,1,61,300,1,");
  EXPECT_EQ(lines[1].substr(lines[1].size() - 5), ",NaN,");  // no difference of kinds
}

TEST(Diff, CutPrintoutNeverEqualsAWholeOne) {
  const std::string whole = read_file(golden("gfortran", "fig06"));
  std::size_t at = 0;
  for (int i = 0; i < 9 + 12 * 40 + 6; ++i) at = whole.find('\n', at) + 1;
  const std::string cut = whole.substr(0, at);
  const Diffed d = diff(whole, cut);
  EXPECT_FALSE(d.same);
  EXPECT_NE(d.report.find("  the printout B ends inside run 1, timestep 200 (line 489): 60 of its "
                          "101 values\n"),
            std::string::npos)
      << d.report;
  EXPECT_NE(d.report.find("  A has 61 tables in this run, B 41\n"), std::string::npos) << d.report;
  EXPECT_FALSE(diff(cut, cut).same);  // a cut printout is not the same as anything
  // Cut at a table's end: fewer tables.
  std::size_t even = 0;
  for (int i = 0; i < 8 + 12 * 40; ++i) even = whole.find('\n', even) + 1;
  const Diffed fewer = diff(whole.substr(0, even), whole);
  EXPECT_FALSE(fewer.same);
  EXPECT_NE(fewer.report.find("  A has 40 tables in this run, B 61\n"), std::string::npos)
      << fewer.report;
}

TEST(Diff, OverflowedTimestepsCompareByPosition) {
  std::string run = kRun;
  run.replace(run.find("TIMESTEP=     5"), 15, "TIMESTEP= *****");
  const std::string twice = run + " TIMESTEP= *****\n   0.00000   0.50000   0.00000\n";
  const Diffed same = diff(twice, twice);
  EXPECT_TRUE(same.same) << same.report;
  EXPECT_NE(same.report.find("run 1: the same (3 tables)"), std::string::npos) << same.report;
  std::string other = twice;
  other.replace(other.rfind("0.50000"), 7, "0.60000");
  const Diffed d = diff(twice, other);
  EXPECT_FALSE(d.same);
  EXPECT_NE(d.report.find("the first at timestep *****, P1 (Y(2)): 0.50000 vs 0.60000"),
            std::string::npos)
      << d.report;
  EXPECT_EQ(d.report.find("not in the other"), std::string::npos) << d.report;
}

// --- the command ------------------------------------------------------------

using test::solwave;

std::string temp(const std::string& name) { return testing::TempDir() + "diff-" + name; }

TEST(DiffCommand, ToleranceRefusedInWords) {
  const std::string a = golden("gfortran", "fig01");
  for (const char* tol : {"nan", "-1", "abc", "inf", "-inf", "1e999"}) {
    SCOPED_TRACE(tol);
    const auto o = solwave(std::string("diff --tol ") + tol + " " + a + " " + a);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.out, "");
    EXPECT_NE(o.err.find("is not allowed: the tolerance is a finite number of 0 or more"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(o.err.find("1.79769"), std::string::npos) << o.err;  // no range of digits
  }
  EXPECT_EQ(solwave("diff -q --tol 0.5 " + a + " " + a).status, 0);
}

TEST(DiffCommand, RunOptions) {
  const auto o =
      solwave("diff --run 8:1 " + golden("gfortran", "all") + " " + golden("gfortran", "fig06"));
  EXPECT_EQ(o.status, 0) << o.out << o.err;
  const auto missing =
      solwave("diff --run 12 " + golden("gfortran", "all") + " " + golden("gfortran", "all"));
  EXPECT_TRUE(refused(missing, "solwave: " + golden("gfortran", "all") +
                                   ": error: there is no run 12 in A (it has 11 runs)\n"));
  for (const char* bad : {"0", "x", "1:", ":2", "2:0", "1:2:3"}) {
    const auto b = solwave(std::string("diff --run ") + bad + " " + golden("gfortran", "all") +
                           " " + golden("gfortran", "all"));
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_NE(b.err.find("a run number is a whole number from 1"), std::string::npos) << b.err;
  }
}

TEST(DiffCommand, CsvFileAndOutputThatIsAnInput) {
  const std::string a = golden("gfortran", "fig04"), b = golden("gfortran", "fig05");
  const std::string out = temp("differences.csv");
  const auto o = solwave("diff -q --csv " + out + " " + a + " " + b);
  EXPECT_EQ(o.status, 1) << o.err;
  const std::string csv = read_file(out);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kDiffCsvHeader);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 393 + 396);  // the two runs' counts
  // An input given as the output: refused, the input untouched.
  const std::string copy = temp("input.out");
  std::ofstream(copy, std::ios::binary) << read_file(a);
  const std::string link = temp("input-link.out");
  unlink(link.c_str());
  ASSERT_EQ(symlink(copy.c_str(), link.c_str()), 0);
  for (const std::string& target : {copy, link}) {
    const auto refused = solwave("diff --csv " + target + " " + copy + " " + b);
    EXPECT_EQ(refused.status, 2);
    EXPECT_EQ(refused.err, "solwave: " + target + ": error: not written: the output " + target +
                               (target == copy ? "" : " (the same file as " + copy + ")") +
                               " is also an input\n");
    EXPECT_EQ(read_file(copy), read_file(a));
  }
  const auto stdin_input = solwave("diff --csv " + copy + " " + b + " - < " + copy);
  EXPECT_EQ(stdin_input.status, 2);
  EXPECT_EQ(read_file(copy), read_file(a));
}

TEST(DiffCommand, FullOutputIsStatus2) {
  const std::string a = golden("gfortran", "all"), b = golden("f2c", "all");
  const auto o = solwave("diff " + a + " " + b + " >/dev/full");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "solwave: <stdout>: error: cannot write the report: No space left on device\n");
  const auto differing = solwave("diff " + golden("gfortran", "fig04") + " " +
                                 golden("gfortran", "fig05") + " >/dev/full");
  EXPECT_EQ(differing.status, 2);
  EXPECT_EQ(solwave("diff -q " + a + " " + b + " >/dev/full").status, 0);  // nothing to write
  EXPECT_EQ(solwave("diff " + a + " /dev/zero 2>/dev/full").status, 2);
}

TEST(DiffCommand, BadInputsGiveOneClearMessage) {
  const std::string a = golden("gfortran", "fig01");
  struct Case {
    std::string input, message;
  } cases[] = {
      {"/dev/zero", "/dev/zero:1: error: a line longer than 133 columns"},
      {kSource + "/decks", kSource + "/decks: error: cannot read the printout: it is a directory"},
      {"/nonexistent/a.out",
       "/nonexistent/a.out: error: cannot open the printout: No such file or directory"},
      {SOLWAVE_BINARY, std::string(SOLWAVE_BINARY) + ":"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.input);
    for (const std::string& order : {a + " " + c.input, c.input + " " + a}) {
      const auto o = solwave("diff " + order);
      EXPECT_EQ(o.status, 2);
      EXPECT_EQ(o.out, "");
      EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
      EXPECT_EQ(o.err.rfind("solwave: " + c.message, 0), 0u) << o.err;
      for (char ch : o.err)
        EXPECT_TRUE(ch == '\n' || (ch >= 0x20 && ch < 0x7f)) << "raw byte in " << o.err;
    }
  }
}

TEST(DiffCommand, ControlBytesInAPrintoutArePrintedPrintably) {
  std::string text = read_file(golden("gfortran", "fig01"));
  text.replace(text.find("     EPS="), 9,
               "\x1b[31m\a\x01"
               "EPS");
  const std::string path = temp("control.out");
  std::ofstream(path, std::ios::binary) << text;
  const auto o = solwave("diff " + golden("gfortran", "fig01") + " " + path);
  EXPECT_TRUE(fails_saying(o, "\\x1b[31m\\x07\\x01EPS"));
  EXPECT_EQ(o.err.find('\x1b'), std::string::npos);
  EXPECT_EQ(o.err.find('\a'), std::string::npos);
}

// A deck of our own: N = 301, DX and DT that F5.3 and F7.5 cannot print.
const char* kDeck301 =
    "       .01        0.        0.  .0066667       10.\n"
    "  301    1    1\n"
    "   .000123       .05    1   80    8\n"
    "    1    7   95\n"
    "  60.  50.  40.  30.  20.  10.\n"
    "  10.  20.  30.  40.  50.  60.\n";

TEST(DiffCommand, CarriageAndCsvComparedWithThePrintout) {
  const std::string deck = temp("301.deck");
  std::ofstream(deck) << kDeck301;
  const std::string printed = temp("301.out"), asa = temp("301.asa"), csv = temp("301.csv");
  ASSERT_EQ(solwave("run " + deck + " > " + printed).status, 0);
  ASSERT_EQ(solwave("run --carriage asa " + deck + " > " + asa).status, 0);
  ASSERT_EQ(solwave("run --format csv " + deck + " > " + csv).status, 0);
  for (const auto& [x, y] : {std::pair{printed, asa}, std::pair{printed, csv}, std::pair{csv, asa},
                             std::pair{csv, csv}}) {
    const auto o = solwave("diff " + x + " " + y);
    EXPECT_EQ(o.status, 0) << x << " " << y << "\n" << o.out << o.err;
  }
  // Figure 6's printout of the f2c build against the core's CSV.
  const std::string fig06 = temp("fig06.csv");
  ASSERT_EQ(solwave("run --format csv " + kSource + "/decks/fig06.deck > " + fig06).status, 0);
  EXPECT_EQ(solwave("diff " + golden("f2c", "fig06") + " " + fig06).status, 0);
  // A CSV value changed by less than F10.5 shows: the same; by more: differs.
  std::string text = read_file(fig06);
  const std::string row = "\n1,5,0.0050000004,1,0.02,";
  const std::size_t at = text.find(row);
  ASSERT_NE(at, std::string::npos);
  const std::size_t y = at + row.size();
  std::string nudged = text;
  nudged.replace(y, text.find(',', y) - y, "0.233101");  // prints 0.23310
  std::ofstream(temp("nudged.csv")) << nudged;
  EXPECT_EQ(solwave("diff -q " + golden("gfortran", "fig06") + " " + temp("nudged.csv")).status, 0);
  nudged.replace(y, nudged.find(',', y) - y, "0.23316");
  std::ofstream(temp("nudged.csv")) << nudged;
  EXPECT_EQ(solwave("diff -q " + golden("gfortran", "fig06") + " " + temp("nudged.csv")).status, 1);
}

// Two printouts of a print-heavy deck, each some tens of MB: diff holds a
// table of each, so its peak memory does not grow with them.
TEST(DiffCommand, MemoryDoesNotGrowWithThePrintouts) {
  if (access("/usr/bin/time", X_OK) != 0) SOLWAVE_SKIP_WITHOUT_TOOL("no /usr/bin/time");
  if (solwave::test::sanitized()) GTEST_SKIP() << "ASan's shadow memory is in the peak";
  const std::string deck = temp("heavy.deck");
  std::ofstream(deck) << "       .01        0.        0.       .02       10.\n"
                         "  510    1    1\n"
                         "     .0001       .02    1 4000    1\n"
                         "    1    7   95\n"
                         "  60.  50.  40.  30.  20.  10.\n"
                         "  10.  20.  30.  40.  50.  60.\n";
  const std::string a = temp("heavy-a.out"), b = temp("heavy-b.out");
  ASSERT_EQ(solwave("run " + deck + " > " + a).status, 0);
  ASSERT_EQ(solwave("run --dialect f2c " + deck + " > " + b).status, 0);
  struct stat size {};
  ASSERT_EQ(stat(a.c_str(), &size), 0);
  EXPECT_GT(size.st_size, 20000000);
  const auto o = test::run_shell("/usr/bin/time -f 'peak %M' " + std::string(SOLWAVE_BINARY) +
                                 " diff " + a + " " + b);
  EXPECT_EQ(o.status, 0) << o.err;
  const long peak_kb = std::stol(o.err.substr(o.err.rfind("peak ") + 5));
  EXPECT_LT(peak_kb, 16 * 1024) << "peak " << peak_kb << " kB";  // the two inputs are 40 MB
  unlink(a.c_str());
  unlink(b.c_str());
}

}  // namespace
}  // namespace solwave::tools
