// The streaming printout reader: bounded lines, every table checked against
// N, the I5 and I3 overflows, and the three sources (the program's records,
// a printout rendered for a line printer, the CSV table) read as one.
// Printouts come from the gfortran reference build and from golden/;
// carriage and CSV renderings from `solwave run`, which is what a user
// hands to diff, plot and analyze.
#include "printout/printout_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "support/command.hpp"
#include "printout/read_error.hpp"
#include "support/files.hpp"
#include "support/missing_tool.hpp"

namespace solwave::printout {
namespace {

const std::string kSource = SOLWAVE_SOURCE_DIR;
using solwave::test::read_file;

std::string golden(const std::string& name) {
  return read_file(kSource + "/golden/gfortran/" + name + ".out");
}

std::string first_lines(const std::string& text, int lines) {
  std::size_t at = 0;
  for (int i = 0; i < lines && at != std::string::npos; ++i) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  return text.substr(0, at);
}

std::string without_line(const std::string& text, int line) {  // line from 1
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  return text.substr(0, begin) + text.substr(text.find('\n', begin) + 1);
}

std::string error_of(const std::string& text) { return read_error(text, "p.out"); }

// An endless stream of one byte, counting what was taken from it.
class Endless : public std::streambuf {
 public:
  explicit Endless(char byte) { block_.assign(4096, byte); }
  long taken = 0;

 protected:
  int_type underflow() override {
    taken += static_cast<long>(block_.size());
    setg(block_.data(), block_.data(), block_.data() + block_.size());
    return traits_type::to_int_type(block_[0]);
  }

 private:
  std::vector<char> block_;
};

TEST(PrintoutStream, EndlessLineEndsTheReadAtOnce) {
  for (char byte : {'\0', ' ', '1'}) {
    Endless source(byte);
    std::istream in(&source);
    PrintoutStream stream(in, "endless");
    try {
      stream.next();
      FAIL() << "no error";
    } catch (const PrintoutError& error) {
      EXPECT_EQ(error.line(), 1);
      EXPECT_NE(std::string(error.what()).find("longer than 133 columns"), std::string::npos);
    }
    EXPECT_LT(source.taken, 1 << 20);  // not the whole "line"
  }
  std::ifstream zero("/dev/zero", std::ios::binary);
  PrintoutStream stream(zero, "/dev/zero");
  EXPECT_THROW(stream.next(), PrintoutError);
}

TEST(PrintoutStream, RecordLengthLimitIs133AfterCarriageReturn) {
  // A 133-column line (with "\r\n") passes the line check and fails as no
  // record; 134 columns fail as too long.
  const std::string ok = error_of(std::string(133, 'x') + "\r\n");
  EXPECT_NE(ok.find("is not a record of the printout"), std::string::npos) << ok;
  const std::string bad = error_of(std::string(134, 'x') + "\n");
  EXPECT_NE(bad.find("a line of 134 columns"), std::string::npos) << bad;
}

TEST(PrintoutStream, MessagesQuotePrintably) {
  const std::string e = error_of("\x1b[2J\a\x01hello\n");
  EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
  EXPECT_EQ(e.find('\a'), std::string::npos) << e;
  EXPECT_NE(e.find("\\x1b[2J\\x07\\x01hello"), std::string::npos) << e;
}

// fig06: N = 101, KMAX 300, IPRINT 5: 8 header records, then 61 tables of
// a TIMESTEP record and 11 records of Y (line 9 + 12 k is TIMESTEP 5 k).
TEST(PrintoutStream, TimestepRecordDeletedMergesTwoTables) {
  const std::string text = without_line(golden("fig06"), 9 + 12 * 22);  // TIMESTEP 110
  const std::string e = error_of(text);
  EXPECT_EQ(e.rfind("p.out:273: error: ", 0), 0u) << e;  // the record past Y(101)
  EXPECT_NE(e.find("timestep 105 (line " + std::to_string(9 + 12 * 21) +
                   ") has more than N = 101 values"),
            std::string::npos)
      << e;
}

TEST(PrintoutStream, LostLineOfATableIsAnError) {
  const std::string e = error_of(without_line(golden("fig06"), 9 + 12 * 3 + 4));
  EXPECT_NE(e.find("timestep 15 (line 45) has 91 values where N = 101"), std::string::npos) << e;
}

TEST(PrintoutStream, CutInsideATableIsIncomplete) {
  // As `head -n 495` cuts it: the table of timestep 200 after 6 of its 11
  // records (`head -n 975` of a longer printout cuts the same way).
  const std::string whole = golden("fig06");
  const Printout cut = read_printout(first_lines(whole, 9 + 12 * 40 + 6), "cut");
  ASSERT_EQ(cut.runs.size(), 1u);
  const printout::Run& run = cut.runs[0];
  ASSERT_EQ(run.tables.size(), 41u);
  EXPECT_TRUE(run.tables[39].complete);
  EXPECT_FALSE(run.tables.back().complete);
  EXPECT_EQ(run.tables.back().timestep, 200);
  EXPECT_EQ(run.tables.back().y.size(), 60u);
  // Cut after the TIMESTEP record itself: a table of no values.
  const Printout bare = read_printout(first_lines(whole, 9 + 12 * 40), "cut");
  EXPECT_FALSE(bare.runs[0].tables.back().complete);
  EXPECT_TRUE(bare.runs[0].tables.back().y.empty());
  // Cut at a table's end: nothing in the printout can tell.
  const Printout even = read_printout(first_lines(whole, 8 + 12 * 40), "cut");
  EXPECT_TRUE(even.runs[0].tables.back().complete);
  // The stream yields the cut table, then the end.
  std::istringstream in(first_lines(whole, 9 + 12 * 40 + 6));
  PrintoutStream stream(in, "cut");
  int tables = 0;
  PrintoutStream::Item item;
  while ((item = stream.next()) != PrintoutStream::Item::end)
    if (item == PrintoutStream::Item::table) ++tables;
  EXPECT_EQ(tables, 41);
  EXPECT_FALSE(stream.table_header().complete);
}

TEST(PrintoutStream, ShortTableFollowedByMoreIsAnError) {
  // A table shorter than N that is not the last: the printout is damaged.
  std::string text = golden("fig06");
  const std::size_t at = text.find(" TIMESTEP=    10\n");
  const std::size_t last = text.rfind('\n', at - 2) + 1;  // Y(101) of timestep 5
  text.erase(last, at - last);
  const std::string e = error_of(text);
  EXPECT_NE(e.find("timestep 5 (line 21) has 100 values where N = 101"), std::string::npos) << e;
}

std::string header(const std::string& n) {
  return "1\n     N= " + n +
         "     TENSION FORMULA= 1\n"
         "     MASS= 0.010     T0= 10.0     ALPHA=  0.000\n"
         "     G=  0.0     EPS= 0.02\n"
         "     DT= 0.00100     DX= 0.020\n"
         " VELOCITIES=   60.\n"
         " VELOCITIES= \n";
}

std::string table(const std::string& k, int n, double y = 0) {
  std::string text = " TIMESTEP= " + k + "\n";
  char field[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(field, sizeof field, "%10.5f", i == 1 ? y : 0.0);
    text += field;
    if (i % 10 == 9 || i == n - 1) text += '\n';
  }
  return text;
}

TEST(PrintoutStream, TimestepOverflowIsKeptAsUnprinted) {
  const Printout p = read_printout(header("  3") + table("99999", 3) + table("*****", 3, 0.5) +
                                       table("*****", 3, 0.25),
                                   "o");
  const auto& tables = p.runs.at(0).tables;
  ASSERT_EQ(tables.size(), 3u);
  EXPECT_TRUE(tables[0].timestep_printed);
  EXPECT_FALSE(tables[1].timestep_printed);
  EXPECT_FALSE(tables[2].timestep_printed);
  EXPECT_EQ(tables[2].y.at(1).value, 0.25);
}

TEST(PrintoutStream, NPrintedAsAsterisksIsFixedByTheFirstTable) {
  const Printout p =
      read_printout(header("***") + table("    0", 1200) + table("    5", 1200), "big");
  ASSERT_EQ(p.runs.at(0).tables.size(), 2u);
  EXPECT_EQ(p.runs[0].n.kind, Value::overflow);
  EXPECT_EQ(p.runs[0].tables[1].y.size(), 1200u);
  // A later table of another count is damage, or a cut at the end.
  const std::string e =
      error_of(header("***") + table("    0", 1200) + table("    5", 1190) + table("   10", 1200));
  EXPECT_NE(e.find("timestep 5 (line 129) has 1190 values where N = 1200"), std::string::npos) << e;
  const Printout cut =
      read_printout(header("***") + table("    0", 1200) + table("    5", 1190), "big");
  EXPECT_FALSE(cut.runs[0].tables[1].complete);
  // "***" is 1000 or more: a first table of 999 followed by more is damage.
  EXPECT_NE(error_of(header("***") + table("    0", 999) + table("    5", 999))
                .find("has 999 values, but N printed \"***\" is 1000 or more"),
            std::string::npos);
}

// --- the three sources ------------------------------------------------------

// The standard output of `solwave ARGUMENTS`, which must succeed.
std::string solwave(const std::string& arguments) {
  const auto outcome = test::solwave(arguments);
  EXPECT_EQ(outcome.status, 0) << arguments << ": " << outcome.err;
  return outcome.out;
}

struct Deck {
  int n;
  const char* dx;
  const char* dt;
  int kmax, iprint;
  const char* eps;
};

std::string deck_text(const Deck& d) {
  char text[512];
  std::snprintf(text, sizeof text,
                "%10s%10s%10s%10s%10s\n%5d%5d%5d\n%10s%10s%5d%5d%5d\n%5d%5d%5d\n"
                "%5s%5s%5s%5s%5s%5s\n%5s%5s%5s%5s%5s%5s\n",
                ".01", "0.", "0.", d.dx, "10.", d.n, 1, 1, d.dt, d.eps, 1, d.kmax, d.iprint, 1, 7,
                95, "60.", "50.", "40.", "30.", "20.", "10.", "10.", "20.", "30.", "40.", "50.",
                "60.");
  return text;
}

const Deck kDecks[] = {
    {31, ".0666667", ".000123", 60, 7, ".02"},
    {301, ".0066667", ".000010", 50, 10, ".1"},
    {510, ".0039216", ".0004", 40, 8, "0."},
    {41, ".02", ".006", 60, 4, "0."},  // decks/unstable.deck's string: blows up
};

TEST(PrintoutStream, CarriageAndCsvReadAsThePrintout) {
  const std::string reference = std::string(SOLWAVE_REFERENCE_DIR) + "/solwave-gfortran";
  if (!std::ifstream(reference)) SOLWAVE_SKIP_WITHOUT_TOOL("no gfortran reference build");
  for (const Deck& d : kDecks) {
    SCOPED_TRACE("N = " + std::to_string(d.n));
    const std::string path = testing::TempDir() + "stream-" + std::to_string(d.n) + ".deck";
    std::ofstream(path) << deck_text(d);
    const auto printed = test::run_shell(reference + " < " + path);
    const std::string carriage = solwave("run --carriage asa " + path);
    const std::string csv = solwave("run --format csv " + path);
    std::istringstream pi(printed.out), ci(carriage), vi(csv);
    PrintoutStream p(pi, "p"), c(ci, "c"), v(vi, "v");
    long tables = 0, lost = 0;
    for (;;) {
      const auto ip = p.next(), ic = c.next(), iv = v.next();
      ASSERT_EQ(ic, ip);
      ASSERT_EQ(iv, ip);
      if (ip == PrintoutStream::Item::end) break;
      if (ip == PrintoutStream::Item::run) {
        EXPECT_EQ(p.source(), Source::printout);
        EXPECT_EQ(c.source(), Source::carriage);
        EXPECT_EQ(v.source(), Source::csv);
        const printout::Run &pr = p.run(), &cr = c.run(), &vr = v.run();
        for (auto member :
             {&printout::Run::n, &printout::Run::tension_formula, &printout::Run::mass,
              &printout::Run::t0, &printout::Run::alpha, &printout::Run::g, &printout::Run::eps,
              &printout::Run::dt, &printout::Run::dx})
          EXPECT_EQ((cr.*member).text, (pr.*member).text);
        EXPECT_EQ(cr.velocities.size(), pr.velocities.size());
        EXPECT_TRUE(vr.exact);
        EXPECT_EQ(vr.n.value, d.n);
        EXPECT_EQ(vr.mass.kind, Value::absent);
        // DX exact: x of particle 1 is the REAL DX.
        EXPECT_EQ(static_cast<float>(vr.dx.value), std::strtof(d.dx, nullptr));
        // DT is t/k: within the rounding of t = k*dt in the REAL.
        const double dt = std::strtof(d.dt, nullptr);
        EXPECT_NEAR(vr.dt.value, dt, dt * 1.2e-7);
        continue;
      }
      ++tables;
      EXPECT_EQ(c.table_header().timestep, p.table_header().timestep);
      EXPECT_EQ(v.table_header().timestep, p.table_header().timestep);
      ASSERT_EQ(c.values(), p.values());
      ASSERT_EQ(v.values(), p.values());
      for (std::size_t i = 0; i < p.values(); ++i) {
        const std::string pt(p.field(i)), ct(c.field(i));
        if (ct[0] == '?') {  // column 1 lost to the carriage control
          EXPECT_EQ(ct.substr(1), pt.substr(1));
          ++lost;
        } else {
          EXPECT_EQ(ct, pt) << "timestep " << p.table_header().timestep << " Y(" << i + 1 << ")";
        }
        // The CSV's REAL printed as F10.5 is the printout's field.
        const Value exact = v.value(i);
        const std::string field(v.field(i));
        char printed_field[64];
        if (exact.kind == Value::number) {
          const double x = std::strtof(field.c_str(), nullptr);
          std::snprintf(printed_field, sizeof printed_field, "%10.5f", x);
          if (std::strlen(printed_field) > 10)
            std::memset(printed_field, '*', 10), printed_field[10] = 0;
          EXPECT_EQ(printed_field, pt) << field;
        } else {
          EXPECT_EQ(exact.kind, p.value(i).kind) << field << " vs " << pt;
        }
      }
    }
    EXPECT_GT(tables, 4);
    if (d.n == 41) {
      EXPECT_GT(lost, 0);  // the blow-up fills column 1
    }
  }
}

TEST(PrintoutStream, EnergyLinesOfEverySourceArePassedOver) {
  const std::string path = testing::TempDir() + "stream-energy.deck";
  std::ofstream(path) << deck_text(kDecks[0]);
  const Printout plain = read_printout(solwave("run " + path), "p");
  for (const char* options : {"--energy", "--energy --carriage asa"}) {
    SCOPED_TRACE(options);
    const Printout p = read_printout(solwave(std::string("run ") + options + " " + path), "e");
    ASSERT_EQ(p.runs.size(), 1u);
    EXPECT_EQ(p.runs[0].tables.size(), plain.runs[0].tables.size());
  }
}

TEST(PrintoutStream, CsvDamageIsAnError) {
  const std::string path = testing::TempDir() + "stream-csv.deck";
  std::ofstream(path) << deck_text(kDecks[0]);
  const std::string csv = solwave("run --format csv " + path);
  // A row lost in the middle; the CSV cut in its last table.
  std::string lost = without_line(csv, 40);
  EXPECT_NE(error_of(lost).find("particle 8 where particle 7 of timestep 7"), std::string::npos)
      << error_of(lost);
  std::string cut = first_lines(csv, 1 + 31 * 5 + 9);
  const Printout p = read_printout(cut, "cut");
  EXPECT_FALSE(p.runs.at(0).tables.back().complete);
  EXPECT_EQ(p.runs[0].tables.back().y.size(), 9u);
  EXPECT_NE(error_of("run,timestep,t,particle,x,y,v\n1,0,0,0,0,abc,0\n").find("y is \"abc\""),
            std::string::npos);
}

// A printout cut inside a line (a full disk, a run killed mid-record) is
// cut, never damaged: at every byte of the first run of Figure 4's
// printout, and of its CSV table, the reader either yields a last table
// cut short or says "the printout is cut"; never "expected a record" or
// "not a number".
TEST(PrintoutStream, ACutInsideALineIsACutNotDamage) {
  const std::string whole = read_file(kSource + "/golden/gfortran/fig04.out");
  std::string csv;
  {
    const auto r = solwave::test::run_shell(std::string(SOLWAVE_BINARY) + " run --format csv " +
                                            kSource + "/decks/fig04.deck");
    ASSERT_EQ(r.status, 0) << r.err;
    csv = r.out;
  }
  int cut_tables = 0, cut_errors = 0;
  const std::string* const texts[] = {&whole, &csv};
  for (const std::string* text : texts) {
    const std::size_t end = std::min<std::size_t>(text->size(), 12000);
    // From the end of the first line (a file of "1" alone, or of part of
    // a CSV header, is no printout).
    for (std::size_t n = text->find('\n') + 2; n < end; ++n) {
      // A cut after a whole line, or before its line end only: no value lost.
      if ((*text)[n - 1] == '\n' || (*text)[n] == '\n') continue;
      SCOPED_TRACE(::testing::Message() << (text == &csv ? "CSV" : "printout") << " cut at " << n);
      try {
        const Printout p = read_printout(text->substr(0, n), "cut.out");
        ASSERT_FALSE(p.runs.empty());
        ASSERT_FALSE(p.runs.back().tables.empty());
        EXPECT_FALSE(p.runs.back().tables.back().complete);
        ++cut_tables;
      } catch (const PrintoutError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("the printout is cut: it ends inside"), std::string::npos) << what;
        ++cut_errors;
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GT(cut_tables, 10000);
  EXPECT_GT(cut_errors, 100);
}

}  // namespace
}  // namespace solwave::printout
