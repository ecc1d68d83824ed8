// A long printout (N = 510, a table every step: many of the printer's
// blocks, written by its writer thread into a pipe, by the run itself to a
// file) to each place a printout goes: the
// same bytes as the gfortran build of the program through -o FILE, a
// redirected standard output and a pipe; a full disk, a closed pipe and a
// signal in the middle of it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/command.hpp"
#include "support/files.hpp"
#include "support/missing_tool.hpp"

namespace solwave::test {
namespace {

const std::string kSolwave = SOLWAVE_BINARY;
const std::string kGfortran = std::string(SOLWAVE_REFERENCE_DIR) + "/solwave-gfortran";
const std::string kF2c = std::string(SOLWAVE_REFERENCE_DIR) + "/solwave-f2c";

std::string dir() {
  static const std::string path = [] {
    std::string p = ::testing::TempDir() + "solwave-sinks-" + std::to_string(::getpid());
    std::filesystem::create_directories(p);
    return p;
  }();
  return path;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Section 3's string, N = 510 unless told, DT as given, a table every step
// unless told.
std::string long_deck(const char* dt, int steps, int particles = 510, int print_interval = 1) {
  char text[512];
  std::snprintf(text, sizeof text,
                "%10s%10s%10s%10s%10s\n%5d%5d%5d\n%10s%10s%5d%5d%5d\n%5d%5d%5d\n"
                "%5s%5s%5s%5s%5s%5s\n%5s%5s%5s%5s%5s%5s\n",
                ".01", "0.", "0.", ".02", "10.", particles, 1, 1, dt, ".02", 1, steps,
                print_interval, 1, 7, 95, "60.", "50.", "40.", "30.", "20.", "10.", "10.", "20.",
                "30.", "40.", "50.", "60.");
  const std::string path = dir() + "/long-" + std::to_string(particles) + "-" + dt + "-" +
                           std::to_string(steps) + "-" + std::to_string(print_interval) + ".deck";
  write_file(path, text);
  return path;
}

TEST(PrintSinks, FileRedirectAndPipeHoldTheProgramsBytes) {
  if (!std::filesystem::exists(kGfortran))
    SOLWAVE_SKIP_WITHOUT_TOOL("no gfortran build of the program");
  // .001 blows up at step 729: asterisks and NaN among the values.
  for (const char* dt : {".0001", ".001"}) {
    SCOPED_TRACE(dt);
    const std::string deck = long_deck(dt, 1500);  // about 8 MB
    const CommandOutcome reference = run_shell("'" + kGfortran + "' < " + deck);
    ASSERT_EQ(reference.status, 0);
    ASSERT_GT(reference.out.size(), 7u << 20);
    const std::string out = dir() + "/sink.lst";
    CommandOutcome o = run_shell(kSolwave + " run -o " + out + " " + deck);
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(read_file(out) == reference.out);
    o = run_shell(kSolwave + " run " + deck + " > " + out);
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(read_file(out) == reference.out);
    o = run_shell(kSolwave + " run " + deck + " | cat");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(o.out == reference.out);
  }
}

// Strings whose last record is not full (N = 31, 301), stable and blowing
// up, in both dialects: the core engine's records (formatted in the
// printer's block, the blow-up watch told which hold numbers only) are the
// reference build's bytes, and it warns exactly as the literal engine does,
// whose records the watch reads field by field.
TEST(PrintSinks, OtherStringsInBothDialectsWarnAsTheLiteralEngine) {
  if (!std::filesystem::exists(kGfortran) || !std::filesystem::exists(kF2c))
    SOLWAVE_SKIP_WITHOUT_TOOL("no gfortran or f2c build of the program");
  for (int particles : {31, 301}) {
    for (const char* dt : {".0001", ".001"}) {
      const std::string deck = long_deck(dt, 1000, particles);
      for (const char* dialect : {"gfortran", "f2c"}) {
        SCOPED_TRACE(std::to_string(particles) + " " + dt + " " + dialect);
        const bool f2c = std::string(dialect) == "f2c";
        const CommandOutcome reference = run_shell("'" + (f2c ? kF2c : kGfortran) + "' < " + deck);
        ASSERT_EQ(reference.status, 0);
        const std::string out = dir() + "/other.lst";
        const std::string run = kSolwave + " run --dialect " + dialect;
        const CommandOutcome core = run_shell(run + " " + deck + " > " + out);
        EXPECT_EQ(core.status, 0) << core.err;
        EXPECT_TRUE(read_file(out) == reference.out);
        const CommandOutcome literal = run_shell(run + " --engine literal " + deck + " | cat");
        EXPECT_EQ(literal.status, 0) << literal.err;
        EXPECT_TRUE(literal.out == reference.out);
        EXPECT_EQ(core.err, literal.err);
        // DT = .001 blows up for both strings; .0001 does not.
        EXPECT_EQ(core.err.find(" blows up: timestep ") != std::string::npos,
                  std::string(dt) == ".001")
            << core.err;
      }
    }
  }
}

TEST(PrintSinks, AFullDiskMidRunIsStatus2WithOneMessage) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP();
  const CommandOutcome o = run_shell(kSolwave + " run " + long_deck(".0001", 300) + " > /dev/full");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err,
            "solwave: <stdout>: error: cannot write the printout: No space left on device\n");
}

TEST(PrintSinks, AClosedPipeEndsItQuietly) {
  const CommandOutcome o = run_shell("bash -c '" + kSolwave + " run " + long_deck(".0001", 300) +
                                     " | head -c 1000 > /dev/null; echo ${PIPESTATUS[0]}'");
  EXPECT_EQ(o.out, "141\n");
  EXPECT_EQ(o.err, "");
}

// SIGTERM in the middle of a long printout, to a file (written by the run)
// or into a FIFO (by the writer thread, while the run makes the next
// records): whole records, the start of the printout, and the process dies
// of the signal.
void expect_a_signal_leaves_whole_records(bool fifo) {
  const std::string deck = long_deck(".0001", 99999);  // about 500 MB if not cut
  const std::string out = dir() + (fifo ? "/cut-fifo.lst" : "/cut.lst");
  const std::string target = fifo ? dir() + "/printout.fifo" : out;
  std::filesystem::remove(out);
  std::filesystem::remove(target);
  // Into the FIFO, cat copies the printout to out.
  const std::string reader =
      fifo ? "mkfifo " + target + "; cat " + target + " > " + out + " & reader=$!; " : "";
  const CommandOutcome o = run_shell(
      "(" + reader + kSolwave + " run -o " + target + " " + deck + " & pid=$!; " +
      "while [ \"$(stat -c %s " + out + " 2>/dev/null || echo 0)\" -lt 3000000 ]; do sleep 0.01; " +
      "done; kill -TERM $pid; wait $pid; echo $?" + (fifo ? "; wait $reader" : "") + ")");
  EXPECT_EQ(o.out, "143\n") << o.err;
  const std::string cut = read_file(out);
  ASSERT_GE(cut.size(), 3000000u);
  ASSERT_LT(cut.size(), 400000000u);
  EXPECT_EQ(cut.back(), '\n');
  const CommandOutcome whole =
      run_shell(kSolwave + " run " + deck + " | head -c " + std::to_string(cut.size()));
  EXPECT_TRUE(whole.out == cut);
  // The last record is a whole one: ten fields, the table's last, or its head.
  const std::string last = cut.substr(cut.rfind('\n', cut.size() - 2) + 1);
  EXPECT_TRUE(last.size() == 101 || last.size() % 10 == 1 || last.rfind(" TIMESTEP=", 0) == 0)
      << last;
}

TEST(PrintSinks, ASignalMidRunLeavesWholeRecords) { expect_a_signal_leaves_whole_records(false); }

TEST(PrintSinks, ASignalMidRunIntoAFifoLeavesWholeRecords) {
  expect_a_signal_leaves_whole_records(true);
}

// A signal while the run prints nothing for long (IPRINT = KMAX = 99999:
// TIMESTEP 0, then steps for minutes or hours) ends it within
// milliseconds, not at the next record: the engine asks after every step
// (the core, in the 1108's arithmetic, also between blocks of particles of
// a step, about 60 ms at N = 99999 on a quiet machine). The printout
// holds what was printed, whole: the header and TIMESTEP 0. Each case's
// time from the signal to the end is printed (on a loaded machine it is
// more than the 100 ms it takes on a quiet one, so the test bounds it
// loosely: a run that waited for its next record would take minutes).
TEST(PrintSinks, ASignalStopsARunThatPrintsNothingForLong) {
  struct Case {
    const char* options;
    int particles;
  };
  for (const Case& c : {Case{"", 99999}, Case{"--arithmetic univac1108", 99999},
                        Case{"--engine literal --arithmetic univac1108", 510}}) {
    SCOPED_TRACE(c.options);
    const std::string deck = long_deck(".0001", 99999, c.particles, 99999);
    const std::string out = dir() + "/quiet.lst";
    std::filesystem::remove(out);
    // The status and the milliseconds from the signal to the end; a run
    // still going after 20 s is killed (status 137).
    const CommandOutcome o = run_shell(
        "(" + kSolwave + " run " + c.options + " -o " + out + " " + deck +
        " & pid=$!; sleep 1; t0=$(date +%s%N); kill -TERM $pid; "
        "(sleep 20; kill -KILL $pid) >/dev/null 2>&1 & dog=$!; wait $pid; s=$?; "
        "t1=$(date +%s%N); kill $dog 2>/dev/null; echo \"$s $(( (t1 - t0) / 1000000 ))\")");
    int status = 0, milliseconds = 0;
    ASSERT_EQ(std::sscanf(o.out.c_str(), "%d %d", &status, &milliseconds), 2) << o.out;
    std::printf("%s N = %d: stopped %d ms after the signal\n", c.options, c.particles,
                milliseconds);
    EXPECT_EQ(status, 143) << o.err;
    EXPECT_LT(milliseconds, 5000);
    const std::string cut = read_file(out);
    ASSERT_FALSE(cut.empty());
    EXPECT_EQ(cut.back(), '\n');
    EXPECT_NE(cut.find(" TIMESTEP=     0\n"), std::string::npos);
    EXPECT_EQ(cut.find(" TIMESTEP=", cut.find(" TIMESTEP=     0\n") + 1), std::string::npos);
    // The records of TIMESTEP 0: N values, ten a record.
    EXPECT_EQ(cut.substr(cut.find(" TIMESTEP=     0\n") + 17).size(),
              static_cast<std::size_t>(c.particles * 10 + (c.particles + 9) / 10));
  }
}

}  // namespace
}  // namespace solwave::test
