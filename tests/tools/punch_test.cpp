// solwave punch: values punched so that they read back bit for bit, the
// deck around them (IV, ITEPS, IEND chaining the runs), spec files, and a
// round trip of every deck of decks/: its values read, punched anew, run,
// and printed exactly as golden/ has its printout.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "deck/deck_cards.hpp"
#include "deck/run_deck.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/printer.hpp"
#include "support/engines.hpp"
#include "support/files.hpp"
#include "tools/deck_check.hpp"
#include "tools/punch.hpp"
#include "support/missing_tool.hpp"

namespace solwave::tools {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const PunchError& error) {
    return error.where().empty() ? error.what() : error.where() + ": " + error.what();
  }
  return "no error";
}

TEST(PunchValue, Reals) {
  EXPECT_EQ(punch_real(".01", 10, 5, "MASS"), ".01");
  EXPECT_EQ(punch_real("0.010", 10, 5, "MASS"), ".01");
  EXPECT_EQ(punch_real("10", 10, 5, "T0"), "10.");
  EXPECT_EQ(punch_real("+1.5e3", 10, 5, "T0"), "1500.");
  EXPECT_EQ(punch_real("0", 10, 5, "G"), "0.");
  EXPECT_EQ(punch_real("-0", 5, 0, "v1"), "-0.");
  EXPECT_EQ(punch_real("1e-12", 10, 5, "DT"), "1.E-12");  // .000000000001 is 13 columns
  EXPECT_EQ(punch_real("60", 5, 0, "v1"), "60.");
  EXPECT_EQ(punch_real("5.50", 5, 0, "v1"), "5.5");
  EXPECT_EQ(punch_real("-1000", 5, 0, "v1"), "-1000");  // d = 0: no point needed, none scaled
  EXPECT_EQ(punch_real("123456.789", 10, 5, "T0"), "123456.789");
  // 1234567.891 is 11 columns; its REAL is 1234567.875, whose shortest
  // decimal is 1234567.9 (the REALs beside it are 1234567.75 and 1234568).
  EXPECT_EQ(punch_real("1234567.891", 10, 5, "T0"), "1234567.9");
}

TEST(PunchValue, RealsRefused) {
  EXPECT_EQ(error_of([] { punch_real("1234.5", 5, 0, "v1 (V(2,2))"); }),
            "v1 (V(2,2)) = 1234.5 does not fit in F5.0 (5 columns): it takes 6 as \"1234.5\"");
  EXPECT_EQ(error_of([] { punch_real(".0012345678", 10, 5, "DT"); }),
            "DT = .0012345678 does not fit in F10.5 (10 columns): it takes 11 as \".0012345678\"");
  EXPECT_EQ(error_of([] { punch_real("abc", 10, 5, "DT"); }),
            "DT = \"abc\" is not a decimal number");
  EXPECT_EQ(error_of([] { punch_real("1,5", 10, 5, "DT"); }),
            "DT = \"1,5\" is not a decimal number");
  EXPECT_EQ(error_of([] { punch_real("1e40", 10, 5, "T0"); }),
            "T0 = 1e40 is out of the range of a REAL (single precision)");
}

TEST(PunchValue, Integers) {
  EXPECT_EQ(punch_integer("101", 5, "N"), "101");
  EXPECT_EQ(punch_integer("007", 5, "N"), "7");
  EXPECT_EQ(punch_integer("-0", 5, "N"), "0");
  EXPECT_EQ(punch_integer("-9999", 5, "N"), "-9999");
  EXPECT_EQ(punch_integer("99999", 5, "N"), "99999");
  EXPECT_EQ(error_of([] { punch_integer("123456", 5, "N"); }),
            "N = 123456 does not fit in I5 (5 columns), which holds -9999 to 99999");
  EXPECT_EQ(error_of([] { punch_integer("-10000", 5, "KMAX"); }),
            "KMAX = -10000 does not fit in I5 (5 columns), which holds -9999 to 99999");
  EXPECT_EQ(error_of([] { punch_integer("1.0", 5, "N"); }), "N = \"1.0\" is not an integer");
}

// The REAL a decimal denotes (std::from_chars is correctly rounded).
float real_of(const std::string& decimal) {
  float value = 0;
  std::from_chars(decimal.data(), decimal.data() + decimal.size(), value);
  return value;
}

std::uint32_t bits(float value) {
  std::uint32_t b;
  std::memcpy(&b, &value, sizeof b);
  return b;
}

// Punched into a card and read back by the program's READ, in both blank
// modes: the REAL of the decimal given, bit for bit.
TEST(PunchValue, ReadBackBitForBit) {
  std::mt19937 random(1972);
  int punched = 0, refused = 0;
  for (int i = 0; i < 20000; ++i) {
    const int digits = 1 + static_cast<int>(random() % 9);
    std::string mantissa;
    for (int k = 0; k < digits; ++k) mantissa += static_cast<char>('0' + random() % 10);
    const int point = static_cast<int>(random() % (digits + 4)) - 2;  // where the point goes
    std::string decimal = (random() % 4 == 0 ? "-" : "");
    if (point <= 0) decimal += "0." + std::string(-point, '0') + mantissa;
    else if (point >= digits) decimal += mantissa + std::string(point - digits, '0');
    else decimal += mantissa.substr(0, point) + "." + mantissa.substr(point);
    if (random() % 8 == 0) decimal += "e" + std::to_string(static_cast<int>(random() % 21) - 10);
    const bool f10 = random() % 2 == 0;
    const int width = f10 ? 10 : 5, d = f10 ? 5 : 0;
    std::string text;
    try {
      text = punch_real(decimal, width, d, "X");
    } catch (const PunchError&) {
      ++refused;
      continue;
    }
    ++punched;
    ASSERT_LE(text.size(), static_cast<std::size_t>(width)) << decimal;
    if (d > 0) {  // a point, or its d digits would be decimals
      ASSERT_NE(text.find('.'), std::string::npos) << decimal << " -> " << text;
    }
    const std::string card = std::string(width - text.size(), ' ') + text;
    for (fio::BlankMode blank : {fio::BlankMode::null, fio::BlankMode::zero}) {
      std::istringstream in(card + "\n");
      fio::CardReader reader(in, "t.deck", blank);
      fio::Format format(f10 ? "(8F10.5)" : "(16F5.0)");
      fio::ReadStatement read(reader, format, "");
      float value = 0;
      read.get(value, "X");
      read.end();
      ASSERT_EQ(bits(value), bits(real_of(decimal)))
          << decimal << " punched \"" << card << "\" read " << value;
    }
  }
  EXPECT_GT(punched, 10000);
  EXPECT_GT(refused, 1000);
}

const std::string kConstants = "       .01        0.        0.       .02       10.\n";

// A run of KMAX steps printed every IPRINT, its other values the defaults.
RunSpec steps(const std::string& kmax, const std::string& iprint) {
  RunSpec run;
  run.kmax = kmax;
  run.iprint = iprint;
  return run;
}

TEST(PunchDeck, OneRunFromValues) {
  // The brief's example: JV = 1 + 6, JV2 = 101 - 6.
  DeckSpec spec;
  RunSpec run = steps("300", "5");
  run.n = "101";
  run.eps = ".02";
  run.dt = ".001";
  run.left = std::vector<std::string>{"60", "50", "40", "30", "20", "10"};
  run.right = std::vector<std::string>{"10", "20", "30", "40", "50", "60"};
  spec.runs.push_back(run);
  EXPECT_EQ(punch_deck(spec), kConstants +
                                  "  101    1    1\n"
                                  "      .001       .02    1  300    5\n"
                                  "    1    7   95\n"
                                  "  60.  50.  40.  30.  20.  10.\n"
                                  "  10.  20.  30.  40.  50.  60.\n");
}

TEST(PunchDeck, ExplicitBoundsPadWithZeros) {
  DeckSpec spec;
  RunSpec run = steps("3", "1");
  run.left = std::vector<std::string>{"1", "2"};
  run.jv = "5";  // V(2..5): 1, 2, 0, 0
  run.right = std::vector<std::string>{"-3"};
  run.jv2 = "97";  // V(97..100): 0, 0, 0, -3
  spec.runs.push_back(run);
  EXPECT_EQ(punch_deck(spec), kConstants +
                                  "  101    1    1\n"
                                  "      .001        0.    1    3    1\n"
                                  "    1    5   97\n"
                                  "   1.   2.   0.   0.\n"
                                  "   0.   0.   0.  -3.\n");
  run.jv = "2";
  spec.runs[0] = run;
  EXPECT_EQ(error_of([&] { punch_deck(spec); }),
            "2 left velocities (v1...) are given, but JV = 2 reads 1 (V(2..JV))");
}

TEST(PunchDeck, SixteenVelocitiesACard) {
  DeckSpec spec;
  RunSpec run = steps("1", "1");
  run.left = std::vector<std::string>(17, "1");
  spec.runs.push_back(run);
  std::string sixteen;
  for (int i = 0; i < 16; ++i) sixteen += "   1.";
  EXPECT_EQ(punch_deck(spec), kConstants +
                                  "  101    1    1\n"
                                  "      .001        0.    1    1    1\n"
                                  "    1   18  101\n" +
                                  sixteen + "\n   1.\n\n");  // V(JV2..100) empty: a blank card
}

TEST(PunchDeck, RefusedValues) {
  DeckSpec spec;
  RunSpec run = steps("1", "1");
  run.n = "123456";
  spec.runs.push_back(run);
  EXPECT_EQ(error_of([&] { punch_deck(spec); }),
            "N = 123456 does not fit in I5 (5 columns), which holds -9999 to 99999");
  spec.runs[0].n.reset();
  spec.runs[0].left = std::vector<std::string>{"60", "1234.5"};
  EXPECT_EQ(error_of([&] { punch_deck(spec); }),
            "v2 (V(3,2)) = 1234.5 does not fit in F5.0 (5 columns): it takes 6 as \"1234.5\"");
  spec.runs[0].left.reset();
  spec.runs[0].kmax.reset();
  EXPECT_EQ(error_of([&] { punch_deck(spec); }), "KMAX is not given (kmax, or --kmax)");
  EXPECT_EQ(error_of([] { punch_deck(DeckSpec{}); }), "no run to punch");
}

// Four runs: new velocities, a new time step, a new string. Each card's
// IV, ITEPS and IEND, worked out from the IF chain after statement 180.
TEST(PunchDeck, ChainedRuns) {
  DeckSpec spec;
  RunSpec first;
  first.kmax = "2";
  first.iprint = "1";
  first.left = std::vector<std::string>{"60"};
  RunSpec second;  // only the velocities change: IV = 0 on the first run's card
  second.left = std::vector<std::string>{"50", "40"};
  RunSpec third;  // EPS changes: ITEPS = 0
  third.eps = ".1";
  RunSpec fourth;  // N changes: IEND = 0
  fourth.n = "21";
  spec.runs = {first, second, third, fourth};
  EXPECT_EQ(punch_deck(spec),
            kConstants +
                "  101    1    0\n"                      // IEND = 0: run 4 follows
                "      .001        0.    0    2    1\n"  // ITEPS = 0: run 3 follows
                "    0    2  101\n"                      // IV = 0: run 2 follows
                "  60.\n\n"
                "    1    3  101\n"
                "  50.  40.\n\n"
                "      .001        .1    1    2    1\n"  // run 3: the string's last time step
                "    1    3  101\n"
                "  50.  40.\n\n"
                "   21    1    1\n"  // run 4: STOP after it
                "      .001        .1    1    2    1\n"
                "    1    3  101\n"
                "  50.  40.\n\n");
  // An explicit chain that reads anew what did not change, and one that
  // would keep what did.
  spec.runs[1].chain = Chain::string;
  const std::string again = punch_deck(spec);
  EXPECT_EQ(again.substr(kConstants.size(), 16), "  101    1    0\n");
  EXPECT_NE(again.find("    1    2  101\n  60.\n\n  101    1    0\n"), std::string::npos) << again;
  spec.runs[3].chain = Chain::timestep;
  EXPECT_EQ(error_of([&] { punch_deck(spec); }),
            "run 4: chain timestep reads no new string card, but N changes from 101 to 21");
  spec.runs[3].chain = Chain::automatic;
  spec.runs[2].chain = Chain::velocities;
  EXPECT_EQ(error_of([&] { punch_deck(spec); }),
            "run 3: chain velocities reads no new time-step card, but EPS changes from 0. to .1");
}

// A 61 KB spec of one anchored list of 20,000 velocities and 200 aliases
// of it made a 20 MB deck at 660 MB of memory; 2000 aliases ran out of
// memory. The velocities are counted as the aliases expand them.
TEST(PunchSpec, AliasesAreCountedAsTheyExpand) {
  std::string values;
  for (int i = 0; i < 20000; ++i) values += i ? ", 1" : "1";
  const std::string anchored = "runs:\n  - &r {kmax: 10, iprint: 5, left: [" + values + "]}\n";
  for (int aliases : {200, 2000}) {
    std::string spec = anchored;
    for (int i = 0; i < aliases; ++i) spec += "  - *r\n";
    try {
      read_spec(spec, "s.yaml");
      ADD_FAILURE() << aliases << " aliases were read";
    } catch (const PunchError& error) {
      EXPECT_EQ(error.where(), "s.yaml:2");
      EXPECT_STREQ(error.what(),
                   "more than 524288 velocities in all, counting each alias (*name) as the "
                   "values it repeats: a spec of 1 MiB written out holds no more");
    }
  }
  // Within the bound, aliases expand as written out.
  std::string spec = anchored;
  for (int i = 0; i < 25; ++i) spec += "  - *r\n";
  const DeckSpec read = read_spec(spec, "s.yaml");
  ASSERT_EQ(read.runs.size(), 26u);
  EXPECT_EQ(read.runs[25].left->size(), 20000u);
}

TEST(PunchSpec, YamlAndJson) {
  // Figure 4 (decks/fig04.deck): two runs chained by ITEPS = 0.
  const std::string yaml =
      "# Figure 4\n"
      "dt: .001\n"
      "kmax: 350\n"
      "iprint: 50\n"
      "left: [40, 40, 40, 40, 40]\n"
      "runs:\n"
      "  - eps: .02\n"
      "  - eps: 0\n";
  std::ifstream in(std::string(SOLWAVE_SOURCE_DIR) + "/decks/fig04.deck", std::ios::binary);
  std::ostringstream fig04;
  fig04 << in.rdbuf();
  EXPECT_EQ(punch_deck(read_spec(yaml, "fig04.yaml")), fig04.str());
  const std::string json =
      R"({"dt": ".001", "kmax": 350, "iprint": 50, "left": [40, 40, 40, 40, 40],)"
      R"( "runs": [{"eps": 0.02}, {"eps": 0, "chain": "timestep"}]})";
  EXPECT_EQ(punch_deck(read_spec(json, "fig04.json")), fig04.str());
  // Without runs, the top level is the one run.
  EXPECT_EQ(punch_deck(read_spec("kmax: 1\niprint: 1\nmass: .02\n", "one.yaml")),
            "       .02        0.        0.       .02       10.\n"
            "  101    1    1\n"
            "      .001        0.    1    1    1\n"
            "    1    1  101\n\n\n");
}

TEST(PunchSpec, Errors) {
  EXPECT_EQ(error_of(
                [] { read_spec("runs:\n  - kmax: 3\n    iprint: 1\n    foo: 2\n", "s.yaml"); }),
            "s.yaml:4: unknown name \"foo\": a run names n, iten, dt, eps, kmax, iprint, left, "
            "right, jv, jv2, chain");
  EXPECT_EQ(error_of([] { read_spec("kmax: [1, 2]\n", "s.yaml"); }),
            "s.yaml:1: kmax takes one number");
  EXPECT_EQ(error_of([] { read_spec("left: 60\n", "s.yaml"); }),
            "s.yaml:1: left takes a list of velocities, e.g. [60, 50, 40]");
  EXPECT_EQ(error_of([] { read_spec("runs:\n  - chain: sideways\n", "s.yaml"); }),
            "s.yaml:2: chain is velocities, timestep or string, not \"sideways\"");
  EXPECT_EQ(error_of([] { read_spec("mass: .01\n", "s.yaml"); }),
            "s.yaml:1: no run: give runs, or the run's values (kmax, iprint, ...) at the top");
  EXPECT_EQ(error_of([] { read_spec("runs: [\n", "s.yaml"); }).substr(0, 26),
            "s.yaml:2: not YAML or JSON");
  // A value refused is placed at its run.
  EXPECT_EQ(
      error_of([] {
        punch_deck(read_spec("kmax: 1\niprint: 1\nruns:\n  - n: 5\n  - n: 123456\n", "s.yaml"));
      }),
      "s.yaml:5: run 2: N = 123456 does not fit in I5 (5 columns), which holds -9999 to 99999");
}

TEST(PunchSpec, EachErrorAtItsLine) {
  // A top-level value is placed at its own line, not at the map's first.
  EXPECT_EQ(error_of([] {
              punch_deck(
                  read_spec("mass: .01\ng: 0\nalpha: 0\ndx: .02\nt0: 10\nn: 101\n"
                            "iten: 1\nkmax: 10\ndt: abc\niprint: 5\n",
                            "s.yaml"));
            }),
            "s.yaml:9: DT = \"abc\" is not a decimal number");
  EXPECT_EQ(error_of([] { punch_deck(read_spec("kmax: 1\niprint: 1\n\nt0: 1e99\n", "s.yaml")); }),
            "s.yaml:4: T0 = 1e99 is out of the range of a REAL (single precision)");
  // A key given twice, at the top or in a run.
  EXPECT_EQ(error_of([] { read_spec("kmax: 10\niprint: 5\nkmax: 20\n", "s.yaml"); }),
            "s.yaml:3: \"kmax\" is given twice, here and on line 1: give it once");
  EXPECT_EQ(error_of(
                [] { read_spec("runs:\n  - kmax: 1\n    iprint: 1\n    kmax: 2\n", "s.yaml"); }),
            "s.yaml:4: \"kmax\" is given twice, here and on line 2: give it once");
  // A second document.
  EXPECT_EQ(error_of([] { read_spec("kmax: 10\niprint: 5\n---\nkmax: 20\n", "s.yaml"); }),
            "s.yaml:3: a second YAML document: a punch spec is one document; put its runs under "
            "runs of the first");
  // Control bytes and escape sequences are quoted as \xNN.
  EXPECT_EQ(
      error_of([] { read_spec("kmax: 1\niprint: 1\n\"\\e[31m\\0x\": 1\n", "s.yaml"); }),
      "s.yaml:3: unknown name \"\\x1b[31m\\x00x\": a spec names mass, g, alpha, dx, t0, runs, "
      "or a run's values");
  EXPECT_EQ(error_of([] { punch_deck(read_spec("kmax: \"1\\a\"\niprint: 1\n", "s.yaml")); }),
            "s.yaml:1: KMAX = \"1\\x07\" is not an integer");
}

// ---------------------------------------------------------------------------
// Every deck of decks/, read with the program's READs, written as a spec
// with each REAL's shortest decimal, punched, run: its printout must be
// golden/gfortran's, byte for byte, and check must find in it nothing but
// what the values themselves cause.

std::string shortest(float value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

DeckSpec spec_of(const std::string& deck) {
  std::istringstream in(deck);
  fio::CardReader reader(in, "t.deck", fio::BlankMode::null);
  core::DeckCards<float> cards(reader);
  DeckSpec spec;
  const auto constants = cards.read_constants();
  spec.mass = shortest(constants.mass);
  spec.g = shortest(constants.gravity);
  spec.alpha = shortest(constants.viscosity);
  spec.dx = shortest(constants.segment);
  spec.t0 = shortest(constants.reference_tension);
  Chain next = Chain::string;
  for (;;) {
    const core::StringCard string = cards.read_string();
    for (;;) {
      const core::TimestepCard<float> step = cards.read_timestep();
      core::VelocityCard ranges;
      do {
        ranges = cards.read_velocity_ranges();
        std::vector<float> first, second;
        cards.read_velocities(first, 2, ranges.jv);
        cards.read_velocities(second, ranges.jv2, core::kSecondVelocitiesLast);
        RunSpec run;
        run.chain = next;
        run.n = std::to_string(string.particles);
        run.iten = std::to_string(string.tension_formula);
        run.dt = shortest(step.timestep);
        run.eps = shortest(step.eps);
        run.kmax = std::to_string(step.timesteps);
        run.iprint = std::to_string(step.print_interval);
        run.jv = std::to_string(ranges.jv);
        run.jv2 = std::to_string(ranges.jv2);
        run.left.emplace();
        for (int i = 2; i <= ranges.jv; ++i) run.left->push_back(shortest(first[i]));
        run.right.emplace();
        for (int i = ranges.jv2; i <= core::kSecondVelocitiesLast; ++i)
          run.right->push_back(shortest(second[i]));
        spec.runs.push_back(run);
        next = Chain::velocities;
      } while (ranges.last_velocities == 0);
      next = Chain::timestep;
      if (step.last_timestep != 0) break;
    }
    next = Chain::string;
    if (string.last_string != 0) return spec;
  }
}

using solwave::test::read_file;

// The warnings check gives, without their places, less those about how a
// field is punched (which a punched deck never has).
std::vector<std::string> value_warnings(const std::string& deck) {
  std::istringstream in(deck);
  std::ostringstream listing, diagnostics;
  CheckOptions options;
  options.listing = false;
  check_deck(in, "t.deck", options, listing, diagnostics);
  std::vector<std::string> warnings;
  std::istringstream lines(diagnostics.str());
  for (std::string line; std::getline(lines, line);) {
    if (line.find("has no decimal point") != std::string::npos ||
        line.find("a comma in column") != std::string::npos ||
        line.find("with blanks ignored") != std::string::npos)
      continue;
    warnings.push_back(line.substr(line.find(": warning: ")));
  }
  return warnings;
}

TEST(PunchRoundTrip, EveryDeckOfDecks) {
  const std::string source = SOLWAVE_SOURCE_DIR;
  int decks = 0, runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source + "/decks")) {
    if (entry.path().extension() != ".deck") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const std::string original = read_file(entry.path().string());
    const DeckSpec spec = spec_of(original);
    const std::string punched = punch_deck(spec);
    EXPECT_EQ(value_warnings(punched), value_warnings(original));
    // Nothing about the punching itself.
    std::istringstream in(punched);
    std::ostringstream listing, diagnostics;
    CheckOptions options;
    options.blank = fio::BlankMode::zero;  // and it reads the same with blanks as zeros
    const CheckResult result = check_deck(in, "t.deck", options, listing, diagnostics);
    EXPECT_EQ(result.errors, 0) << diagnostics.str();
    EXPECT_EQ(static_cast<std::size_t>(result.warnings), value_warnings(original).size())
        << diagnostics.str();

    for (fio::BlankMode blank : {fio::BlankMode::null, fio::BlankMode::zero}) {
      std::istringstream deck(punched);
      fio::CardReader cards(deck, name, blank);
      fio::Printer printer(fio::Dialect::gfortran);
      std::ostringstream warnings;
      core::run_deck(cards, printer, {}, warnings);
      EXPECT_EQ(printer.text(), read_file(source + "/golden/gfortran/" + name + ".out"));
      EXPECT_FALSE(cards.next_card().has_value());  // no card left over
    }
    ++decks;
    runs += static_cast<int>(spec.runs.size());
  }
  EXPECT_EQ(decks, 20);
  EXPECT_GT(runs, 30);
}

// The same punched decks through legacy/solwave.f itself, built by gfortran
// with BLANK='NULL' and with BLANK='ZERO' (every blank a zero, as a 1972
// card reader): both print golden/gfortran's printout.
TEST(PunchRoundTrip, TheFortranProgramReadsThemAlike) {
  const std::string source = SOLWAVE_SOURCE_DIR;
  const std::string references = SOLWAVE_REFERENCE_DIR;
  for (const char* build : {"solwave-gfortran", "solwave-gfortran-bz"}) {
    const std::string program = references + "/" + build;
    if (!std::filesystem::exists(program))
      SOLWAVE_SKIP_WITHOUT_TOOL(program + " absent: install gfortran to build it");
    for (const auto& entry : std::filesystem::directory_iterator(source + "/decks")) {
      if (entry.path().extension() != ".deck") continue;
      const std::string name = entry.path().stem().string();
      SCOPED_TRACE(std::string(build) + " " + name);
      const std::string punched = punch_deck(spec_of(read_file(entry.path().string())));
      const test::RunResult result = test::run_program(program, punched);
      EXPECT_EQ(result.status, 0);
      EXPECT_EQ(result.printout, read_file(source + "/golden/gfortran/" + name + ".out"));
    }
  }
}

}  // namespace
}  // namespace solwave::tools
