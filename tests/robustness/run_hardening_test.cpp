// `solwave run` hardened, and the guarantees every command shares: messages
// that never crash, out of memory, the output file (never an input, never
// emptied for nothing, locked, whole records after a signal), a bounded
// deck reader, a deck piped in slowly, blow-ups, cards after the STOP,
// --progress and --threads.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "robustness/robust_support.hpp"
#include "support/command.hpp"
#include "support/files.hpp"
#include "support/sanitized.hpp"
#include "support/compare.hpp"
#include "support/missing_tool.hpp"

namespace solwave::test {
namespace {

namespace fs = std::filesystem;
const std::string kSource = SOLWAVE_SOURCE_DIR;
const std::string kSolwave = SOLWAVE_BINARY;
const std::string kFig01 = source_deck("fig01");

std::string dir() { return scratch_dir("solwave-run-hardening"); }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// solwave ARGS through the shell; ARGS may redirect standard error itself
// (a group, so that its 2> comes after run_shell's own).
CommandOutcome sh(const std::string& args) { return run_shell("(" + kSolwave + " " + args + ")"); }

std::string bad_deck() {
  const std::string path = dir() + "/bad.deck";
  write_file(path, "       .01        0.        0.       .0x       10.\n");
  return path;
}

// A deck of one run: N particles, KMAX steps, a table every IPRINT.
std::string long_deck(int n, int kmax, int iprint) {
  char cards[512];
  std::snprintf(cards, sizeof cards,
                "       .01        0.        0.       .02       10.\n"
                "%5d    1    1\n"
                "      .001        0.    1%5d%5d\n"
                "    1    6  101\n"
                "  40.  40.  40.  40.  40.\n\n",
                n, kmax, iprint);
  return cards;
}

// ---- diagnostics ---------------------------------------------------------

TEST(Diagnostics, AnUnwritableStandardErrorIsStatus2NeverAnAbort) {
  const std::string bad = bad_deck();
  for (const std::string& args :
       {"run " + bad + " 2>/dev/full", "run " + bad + " 2>&-", std::string("--bogus 2>/dev/full"),
        "chek " + bad + " 2>/dev/full", std::string("run --threads 0 2>/dev/full")}) {
    SCOPED_TRACE(args);
    EXPECT_EQ(sh(args).status, 2);
  }
}

TEST(Diagnostics, ALostWarningIsStatus2) {
  // decks/edges.deck runs to its STOP with the core's warnings (N below 2).
  const std::string edges = kSource + "/decks/edges.deck";
  EXPECT_EQ(sh("run " + edges + " >/dev/null").status, 0);
  EXPECT_NE(sh("run " + edges + " >/dev/null").err.find("warning:"), std::string::npos);
  EXPECT_EQ(sh("run " + edges + " >/dev/null 2>/dev/full").status, 2);
}

TEST(Diagnostics, AFailedWriteOfTheHelpIsStatus2) {
  EXPECT_EQ(sh("--help >/dev/full").status, 2);
  EXPECT_EQ(sh("run --help >/dev/full").status, 2);
  EXPECT_EQ(sh("help run >/dev/full").status, 2);
}

// ---- out of memory -------------------------------------------------------

bool have_prlimit() { return std::system("prlimit --version >/dev/null 2>&1") == 0; }

// Each command under an address-space limit, on an input that needs more.
TEST(OutOfMemory, EveryCommandSaysSoWithStatus2) {
  if (!have_prlimit()) GTEST_SKIP() << "no prlimit";
  if (solwave::test::sanitized())
    GTEST_SKIP() << "an address-space limit cannot hold ASan's shadow";
  const std::string big = dir() + "/big.deck";
  write_file(big, long_deck(99999, 99999, 1));
  // A deck with a million cards after its STOP: check lists every one.
  const std::string many = dir() + "/many.deck";
  {
    std::ofstream out(many, std::ios::binary);
    out << read_file(kFig01);
    const std::string card(79, 'x');
    for (int k = 0; k < 1000000; ++k) out << card << '\n';
  }
  // A printout of 10 MB for diff: it reads both whole.
  const std::string printout = dir() + "/big.out";
  write_file(dir() + "/wide.deck", long_deck(20000, 50, 1));
  ASSERT_EQ(sh("run -o " + printout + " " + dir() + "/wide.deck 2>/dev/null").status, 0);
  // A spec of a million values for punch.
  const std::string spec = dir() + "/big.yaml";
  {
    std::ofstream out(spec, std::ios::binary);
    out << "kmax: 10\niprint: 5\nleft: [";
    for (int k = 0; k < 1000000; ++k) out << "1.0, ";
    out << "1.0]\n";
  }
  // The limit is 50 MB of address space: a run of fig01 fits in a third of
  // it, analyze's report of this deck needs more than 60 MB. (At 100 MB the
  // report fitted, once the command stopped mapping the figure libraries.)
  // The time limit only ends a hang: analyze steps N = 99999 until its
  // report no longer fits, which takes seconds on a busy machine.
  const std::string limit = "prlimit --as=50000000 timeout 300 ";
  // The limit leaves room for a run, whose memory is bounded by N: the
  // out-of-memory path of run is its own (a message at the card).
  EXPECT_EQ(run_shell(limit + kSolwave + " run " + kFig01 + " >/dev/null").status, 0);
  // check holds every card it lists, and analyze the report of every
  // printed timestep (here 99,999 of them): they run out, and say so.
  for (const std::string& args : {"check " + many, "analyze " + big}) {
    SCOPED_TRACE(args);
    const CommandOutcome o = run_shell("(" + limit + kSolwave + " " + args + " >/dev/null)");
    EXPECT_EQ(o.status, 2) << o.err.substr(0, 400);
    EXPECT_NE(o.err.find("solwave: error: out of memory"), std::string::npos)
        << o.err.substr(0, 400);
  }
  // The others stream or bound their input: under the same limit each ends
  // as it would without it (diff compares, plot refuses
  // more panels than a figure holds, punch a spec of more than 1 MiB), and
  // none aborts.
  const struct {
    std::string args;
    int status;
    std::string message;
  } bounded[] = {{"diff " + printout + " " + printout, 0, ""},
                 {"plot " + big, 2, "more timesteps than a plot holds"},
                 {"punch " + spec, 2, "larger than 1048576 bytes"}};
  for (const auto& c : bounded) {
    SCOPED_TRACE(c.args);
    const CommandOutcome o = run_shell("(" + limit + kSolwave + " " + c.args + " >/dev/null)");
    EXPECT_EQ(o.status, c.status) << o.err.substr(0, 400);
    EXPECT_NE(o.err.find(c.message), std::string::npos) << o.err.substr(0, 400);
    EXPECT_EQ(o.err.find("out of memory"), std::string::npos) << o.err.substr(0, 400);
  }
}

// ---- the output file -----------------------------------------------------

TEST(OutputFile, AnOutputThatIsAnInputIsRefusedAndTheInputUntouched) {
  const std::string d = dir();
  const std::string deck = d + "/victim.deck";
  const std::string text = read_file(kFig01);
  write_file(deck, text);
  fs::remove(d + "/link.deck");
  fs::create_symlink(deck, d + "/link.deck");
  fs::remove(d + "/hard.deck");
  fs::create_hard_link(deck, d + "/hard.deck");
  const struct {
    std::string args, where, message;
  } cases[] = {
      {"run " + deck + " -o " + deck, deck,
       "not written: the output " + deck + " is also an input"},
      {"run " + deck + " -o " + d + "/./victim.deck", d + "/./victim.deck",
       "not written: the output " + d + "/./victim.deck (the same file as " + deck +
           ") is also an input"},
      {"run " + d + "/link.deck -o " + deck, deck, ""},
      {"run " + deck + " -o " + d + "/hard.deck", d + "/hard.deck", ""},
      {"run -o " + deck + " < " + deck, deck,
       "not written: the output " + deck + " (the same file as <stdin>) is also an input"},
      {"--engine literal " + deck + " -o " + d + "/link.deck", d + "/link.deck", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const CommandOutcome o = sh(c.args);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.out, "");
    EXPECT_EQ(o.err.rfind("solwave: " + c.where + ": error: ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find("is also an input\n"), std::string::npos) << o.err;
    if (!c.message.empty()) {
      EXPECT_EQ(o.err, "solwave: " + c.where + ": error: " + c.message + "\n");
    }
    EXPECT_EQ(read_file(deck), text);
  }
}

TEST(OutputFile, AnExistingFileIsNotEmptiedWhenNothingIsPrinted) {
  const std::string out = dir() + "/r1.txt";
  write_file(out, "an earlier printout\n");
  const CommandOutcome o = sh("run " + bad_deck() + " -o " + out);
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(read_file(out), "an earlier printout\n");
  // Nor is a file made that was not there.
  fs::remove(dir() + "/absent.txt");
  EXPECT_EQ(sh("run " + bad_deck() + " -o " + dir() + "/absent.txt").status, 2);
  EXPECT_FALSE(fs::exists(dir() + "/absent.txt"));
}

TEST(OutputFile, AnExistingFileIsReplacedWholeWhenThereIsAPrintout) {
  const std::string out = dir() + "/replaced.txt";
  write_file(out, std::string(200000, 'x'));  // longer than the printout
  const CommandOutcome o = sh("run " + kFig01 + " -o " + out);
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(read_file(out), read_file(kSource + "/golden/gfortran/fig01.out"));
}

TEST(OutputFile, ASecondWriterIsRefusedAndTheFileLeftToTheFirst) {
  const std::string out = dir() + "/locked.txt";
  write_file(out, "the first writer's\n");
  const int fd = open(out.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  const CommandOutcome o = sh("run " + kFig01 + " -o " + out);
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "solwave: " + out +
                       ": error: not written: another process is writing it (it holds a lock on "
                       "it)\n");
  EXPECT_EQ(read_file(out), "the first writer's\n");
  close(fd);
  // Two solwaves at once on one file: one is refused, the other's printout
  // is whole.
  const std::string deck = dir() + "/two.deck";
  write_file(deck, long_deck(2000, 20000, 1000));
  const CommandOutcome both = run_shell("(" + kSolwave + " run -o " + out + " " + deck + " & " +
                                        kSolwave + " run -o " + out + " " + deck + "; wait) 2>&1");
  const std::string whole = sh("run " + deck).out;
  EXPECT_EQ(read_file(out), whole);
}

// solwave ARGS with standard input from in_fd (-1: the test's own).
int spawn(const std::vector<std::string>& args, int in_fd, const std::string& out_path,
          const std::string& err_path) {
  std::vector<std::string> argv{kSolwave};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildStreams streams;
  streams.in_fd = in_fd;
  streams.out_path = out_path;
  streams.err_path = err_path;
  return spawn_program(argv, streams);
}

bool wait_for(const std::function<bool()>& ready, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return ready();
}

std::uintmax_t size_of(const std::string& path) {
  std::error_code error;
  const auto size = fs::file_size(path, error);
  return error ? 0 : size;
}

// A signal in the middle of a run: FILE holds whole records, the start of
// the whole printout, and the process dies of the signal.
TEST(Signals, ARunCutByASignalLeavesWholeRecordsAndDiesOfIt) {
  const std::string deck = dir() + "/signal.deck";
  write_file(deck, long_deck(5000, 99999, 100));
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(signal_number);
    const std::string out = dir() + "/signal.out";
    fs::remove(out);
    const pid_t pid =
        spawn({"run", "-o", out, deck}, -1, dir() + "/signal.stdout", dir() + "/signal.err");
    ASSERT_TRUE(wait_for([&] { return size_of(out) > 0; }, 20));
    kill(pid, signal_number);
    EXPECT_EQ(wait_status(pid), 128 + signal_number);
    EXPECT_EQ(read_file(dir() + "/signal.err").find("error"), std::string::npos);
    const std::string cut = read_file(out);
    ASSERT_FALSE(cut.empty());
    EXPECT_EQ(cut.back(), '\n');
    // The start of the printout the run would have printed, record for record.
    const CommandOutcome whole =
        run_shell(kSolwave + " run " + deck + " | head -c " + std::to_string(cut.size()));
    EXPECT_EQ(whole.out, cut);
    // Every table record is whole: 10 fields of 10, or the last of a table.
    const std::string last = cut.substr(cut.rfind('\n', cut.size() - 2) + 1);
    EXPECT_TRUE(last.size() == 101 || last.rfind(" TIMESTEP=", 0) == 0 || last.size() % 10 == 1)
        << last;
  }
}

// A deck piped in slowly: the first run's printout is out before the rest
// of the deck exists; then a signal while solwave waits ends it at once.
TEST(SlowDeck, EachRunIsPrintedBeforeTheNextCardsExist) {
  const std::string fig04 = read_file(kSource + "/decks/fig04.deck");
  const std::string reference = read_file(kSource + "/golden/gfortran/fig04.out");
  const std::string first_run =
      reference.substr(0, reference.find("     N= ", reference.find("     N= ") + 1));
  const std::vector<std::string> cards = cards_of(fig04);
  const std::string first_cards = deck_of(cards, 6), rest = fig04.substr(first_cards.size());
  for (const char* engine : {"core", "literal"}) {
    SCOPED_TRACE(engine);
    for (bool finish : {true, false}) {
      int fds[2];
      ASSERT_EQ(pipe(fds), 0);
      const std::string out = dir() + "/slow.out";
      const pid_t pid = spawn({"run", "--engine", engine}, fds[0], out, dir() + "/slow.err");
      close(fds[0]);
      ASSERT_EQ(write(fds[1], first_cards.data(), first_cards.size()),
                static_cast<ssize_t>(first_cards.size()));
      EXPECT_TRUE(wait_for([&] { return size_of(out) >= first_run.size(); }, 20));
      EXPECT_EQ(read_file(out), first_run);
      if (finish) {
        ASSERT_EQ(write(fds[1], rest.data(), rest.size()), static_cast<ssize_t>(rest.size()));
        close(fds[1]);
        EXPECT_EQ(wait_status(pid), 0);
        EXPECT_EQ(read_file(out), reference);
      } else {
        kill(pid, SIGTERM);
        EXPECT_EQ(wait_status(pid), 128 + SIGTERM);
        close(fds[1]);
        EXPECT_EQ(read_file(out), first_run);
      }
    }
  }
}

// ---- bounded cards -------------------------------------------------------

TEST(BoundedCards, DevZeroEndsAtOnceWithAMessage) {
  if (solwave::test::sanitized())
    GTEST_SKIP() << "an address-space limit cannot hold ASan's shadow";
  for (const char* command : {"run", "check --quiet"}) {
    SCOPED_TRACE(command);
    // As text cards: one endless card.
    CommandOutcome o = run_shell("prlimit --as=200000000 timeout 20 " + kSolwave + " " + command +
                                 " --cards text /dev/zero");
    EXPECT_TRUE(fails_saying(o,
                             "solwave: /dev/zero:1:65537: error: card 1 is longer than 65536 "
                             "columns"));
    // Zeros are no deck for --cards auto, not an endless one of blank
    // column-binary cards (tests/cards/cli_test.cpp has the message).
    o = run_shell("prlimit --as=200000000 timeout 20 " + kSolwave + " " + command + " /dev/zero");
    EXPECT_TRUE(fails_saying(o,
                             "solwave: /dev/zero:1:1: error: the deck begins with 160 zero "
                             "bytes: not a card of a deck"));
  }
  // A long card after good ones is named at its number.
  const std::string deck = dir() + "/long-card.deck";
  std::string text = read_file(kFig01);
  text.insert(text.find('\n') + 1, std::string(70000, ' ') + "\n");
  write_file(deck, text);
  const CommandOutcome o = sh("run " + deck);
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.rfind("solwave: " + deck + ":2:65537: error: card 2 is longer", 0), 0u) << o.err;
}

// ---- blow-ups ------------------------------------------------------------

// The first printed timestep of each run that holds a value F10.5 cannot
// print as a number, found in the reference build's printout.
struct BlowUp {
  int run;
  std::string timestep;
  long particle;
};
std::vector<BlowUp> blow_ups_in(const std::string& printout) {
  std::vector<BlowUp> found;
  int run = 0;
  bool told = false, table = false;
  std::string timestep;
  long index = 0;
  std::size_t start = 0;
  while (start < printout.size()) {
    std::size_t end = printout.find('\n', start);
    if (end == std::string::npos) end = printout.size();
    const std::string line = printout.substr(start, end - start);
    start = end + 1;
    if (line.rfind("     N=", 0) == 0) {
      ++run, told = false, table = false;
    } else if (line.rfind(" TIMESTEP=", 0) == 0) {
      table = true, index = 0;
      timestep = std::regex_replace(line.substr(10), std::regex("^ +"), "");
    } else if (table) {
      for (std::size_t at = 0; at + 10 <= line.size(); at += 10, ++index) {
        const std::string field = line.substr(at, 10);
        if (!told && field.find_first_of("*NnIi") != std::string::npos) {
          found.push_back({run, timestep, index});
          told = true;
        }
      }
    }
  }
  return found;
}

TEST(BlowUps, EachRunThatBlowsUpIsToldOnceOnStandardErrorOnly) {
  const std::string gfortran = reference_program("gfortran"), f2c = reference_program("f2c");
  if (gfortran.empty() || f2c.empty()) SOLWAVE_SKIP_WITHOUT_TOOL("no reference builds");
  // decks/unstable.deck (linear, Courant number 1.342), and a law-2 deck
  // whose DT is far too long for its velocities.
  const std::string law2 = dir() + "/law2-blows-up.deck";
  write_file(law2, std::string("       .01        0.        .5       .02       10.\n") +
                       "  101    2    1\n      .004        0.    1  200   10\n"
                       "    1    6  101\n 100. 100. 100. 100. 100.\n\n");
  for (const std::string& deck : {kSource + "/decks/unstable.deck", law2}) {
    for (const char* dialect : {"gfortran", "f2c"}) {
      const std::string reference =
          run_shell((std::string(dialect) == "f2c" ? f2c : gfortran) + " < " + deck).out;
      const std::vector<BlowUp> expected = blow_ups_in(reference);
      ASSERT_FALSE(expected.empty()) << deck << " does not blow up";
      for (const char* engine : {"core", "literal"}) {
        SCOPED_TRACE(deck + " " + dialect + " " + engine);
        const CommandOutcome o =
            sh(std::string("run --engine ") + engine + " --dialect " + dialect + " " + deck);
        EXPECT_EQ(o.status, 0) << o.err;
        // The program's printout, untouched; the sanitized build orders
        // law 2's NaN operands otherwise, so in the f2c dialect there the
        // signs are folded (docs/fidelity.md, "The sign of a NaN").
        if (solwave::test::sanitized() && std::string(dialect) == "f2c") {
          EXPECT_EQ(fold_nan_signs(o.out), fold_nan_signs(reference));
        } else {
          EXPECT_EQ(o.out, reference);
        }
        std::size_t lines = 0, at = 0;
        for (const BlowUp& b : expected) {
          const std::string head = "solwave: " + deck + ": warning: run " + std::to_string(b.run) +
                                   " blows up: timestep " + b.timestep + " prints \"";
          at = o.err.find(head, at);
          ASSERT_NE(at, std::string::npos) << o.err;
          const std::string tail = " for particle P" + std::to_string(b.particle) + " (Y(" +
                                   std::to_string(b.particle + 1) + "))";
          EXPECT_NE(o.err.find(tail, at), std::string::npos) << o.err;
          ++lines;
        }
        EXPECT_EQ(static_cast<std::size_t>(std::count(o.err.begin(), o.err.end(), '\n')), lines)
            << o.err;
      }
    }
  }
  // A stable run is not told of.
  EXPECT_EQ(sh("run " + kFig01).err, "");
}

// ---- cards after the STOP, progress, threads ------------------------------

TEST(RunWarnings, CardsAfterTheStopAreToldAsCheckTellsThem) {
  const std::string deck = dir() + "/extra.deck";
  write_file(deck, read_file(kFig01) + "  extra card\n  another\n");
  const CommandOutcome o = sh("run " + deck);
  EXPECT_EQ(o.status, 0);
  EXPECT_EQ(o.out, read_file(kSource + "/golden/gfortran/fig01.out"));
  const int stop = static_cast<int>(cards_of(read_file(kFig01)).size());
  const std::string where = deck + ":" + std::to_string(stop + 1) + ":1: warning: ";
  EXPECT_EQ(o.err, "solwave: " + where + "cards " + std::to_string(stop + 1) + "-" +
                       std::to_string(stop + 2) +
                       " are never read: the program stops (STOP) after card " +
                       std::to_string(stop) + "\n");
  // check says the same of it.
  EXPECT_NE(sh("check --quiet " + deck).err.find(where + "cards"), std::string::npos);
}

TEST(RunOptions, ProgressOnAndOff) {
  // The line is shown once a run has stepped for a second
  // (deck/progress.cpp). The deck runs just over that on this build and
  // machine, sanitized or not: N = 99999 and a KMAX aimed at 1.3 s from the
  // time the last try took, until a run with --progress shows the line.
  const std::string deck = dir() + "/progress.deck";
  long kmax = 1000;
  CommandOutcome on;
  for (;;) {
    write_file(deck, long_deck(99999, kmax, kmax));
    const auto start = std::chrono::steady_clock::now();
    on = sh("run --progress -o /dev/null " + deck);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    ASSERT_EQ(on.status, 0) << on.err;
    if (on.err.find('\r') != std::string::npos) break;
    // A run of three seconds has stepped for more than one: the line is due.
    ASSERT_LT(took.count(), 3.0) << "KMAX = " << kmax << ": no progress line:\n" << on.err;
    ASSERT_LT(kmax, 99999) << "the longest deck ran in " << took.count() << " s";
    kmax = std::min(99999L, std::max(2 * kmax, static_cast<long>(kmax * 1.3 / took.count())));
  }
  EXPECT_NE(on.err.find("\rsolwave: run 1: timestep "), std::string::npos) << on.err;
  EXPECT_TRUE(on.err.ends_with(" of " + std::to_string(kmax) + " (100%)\n")) << on.err;
  // The same deck, as long: no line unless asked for.
  const CommandOutcome off = sh("run --no-progress -o /dev/null " + deck);
  EXPECT_EQ(off.err.find('\r'), std::string::npos) << off.err;
  // Standard error is no terminal: off by default.
  EXPECT_EQ(sh("run -o /dev/null " + deck).err.find('\r'), std::string::npos);
  // The last of the two counts.
  EXPECT_EQ(sh("run --progress --no-progress -o /dev/null " + deck).err.find('\r'),
            std::string::npos);
}

TEST(RunOptions, ThreadsAreCappedAtTheProcessors) {
  const CommandOutcome o = sh("run --threads 1000 " + kFig01);
  EXPECT_EQ(o.status, 0);
  EXPECT_EQ(o.out, read_file(kSource + "/golden/gfortran/fig01.out"));
  EXPECT_TRUE(std::regex_match(o.err, std::regex("solwave: run: note: --threads 1000: [0-9]+ "
                                                 "processors? to run on; using [0-9]+\n")))
      << o.err;
}

// One processor for it (taskset): the note says 1.
TEST(RunOptions, ThreadsAreCappedAtTheProcessorsTasksetAllows) {
  if (std::system("taskset --version >/dev/null 2>&1") != 0)
    SOLWAVE_SKIP_WITHOUT_TOOL("taskset (util-linux) is not installed");
  const CommandOutcome one = run_shell("taskset -c 0 " + kSolwave + " run --threads 2 " + kFig01);
  EXPECT_EQ(one.err, "solwave: run: note: --threads 2: 1 processor to run on; using 1\n");
}

}  // namespace
}  // namespace solwave::test
