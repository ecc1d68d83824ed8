// Every command's files through the one output layer: the lock, the
// same-file rule on -o and on standard output, nothing emptied by a
// command that fails first, whole records after a full disk; and every
// message quoting what it did not write once, control characters never
// raw, long values cut.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/command.hpp"
#include "support/files.hpp"

namespace solwave::test {
namespace {

namespace fs = std::filesystem;
const std::string kSolwave = SOLWAVE_BINARY;
const std::string kSource = SOLWAVE_SOURCE_DIR;

std::string dir() { return scratch_dir("solwave-output-layer"); }
void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
CommandOutcome sh(const std::string& args) { return run_shell("(" + kSolwave + " " + args + ")"); }
std::string golden(const std::string& name) {
  return kSource + "/golden/gfortran/" + name + ".out";
}

// Whether text holds a control character: a message must hold none.
bool has_control(const std::string& text) {
  for (char c : text)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f) return true;
  return false;
}

TEST(OutputLayer, EveryWriterKeepsToTheLock) {
  const std::string out = dir() + "/locked.out";
  write_file(out, "the first writer's\n");
  const int fd = open(out.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  const std::string a = golden("fig06"), b = golden("fig04");
  for (const std::string& args :
       {"diff --csv " + out + " " + a + " " + b, "punch --kmax 10 --iprint 5 -o " + out,
        "cards convert --to column-binary -o " + out + " " + source_deck("fig06"),
        "analyze -o " + out + " " + source_deck("fig06")}) {
    SCOPED_TRACE(args);
    const CommandOutcome o = sh(args);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.err, "solwave: " + out +
                         ": error: not written: another process is writing it (it holds a lock "
                         "on it)\n");
    EXPECT_EQ(read_file(out), "the first writer's\n");
  }
  close(fd);
}

TEST(OutputLayer, ADiffThatFailsLeavesTheCsvAsItWas) {
  const std::string csv = dir() + "/kept.csv";
  write_file(csv, "an earlier diff\n");
  const CommandOutcome o =
      sh("diff --run 5 --csv " + csv + " " + golden("fig06") + " " + golden("fig06"));
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(read_file(csv), "an earlier diff\n");
  // A diff of two equal printouts: the header alone.
  EXPECT_EQ(sh("diff -q --csv " + csv + " " + golden("fig06") + " " + golden("fig06")).status, 0);
  EXPECT_EQ(read_file(csv), "run_a,run_b,table,timestep,particle,a,b,difference\n");
  // --csv - is standard output, in place of the report; no file "-".
  const std::string work = dir() + "/dash";
  fs::create_directories(work);
  const CommandOutcome dash = run_shell("cd " + work + " && " + kSolwave + " diff --csv - " +
                                        golden("fig06") + " " + golden("fig04"));
  EXPECT_EQ(dash.status, 1) << dash.err;
  EXPECT_EQ(dash.out.rfind("run_a,run_b,table,", 0), 0u) << dash.out.substr(0, 200);
  EXPECT_FALSE(fs::exists(work + "/-"));
}

TEST(OutputLayer, StandardOutputIsNeverAnInput) {
  const std::string deck = dir() + "/d.deck";
  const std::string text = read_file(source_deck("fig06"));
  write_file(deck, text);
  const std::string spec = dir() + "/s.yaml";
  write_file(spec, "kmax: 10\niprint: 5\n");
  const std::string a = dir() + "/a.out";
  write_file(a, read_file(golden("fig06")));
  const struct {
    std::string args, victim, where, also;
  } cases[] = {
      {"check " + deck + " >> " + deck, deck, "<stdout>", deck},
      {"diff " + a + " " + golden("fig04") + " >> " + a, a, "<stdout>", a},
      {"punch - -o " + spec + " < " + spec, spec, spec, "<stdin>"},
      {"punch " + spec + " >> " + spec, spec, "<stdout>", spec},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const std::string before = read_file(c.victim);
    const CommandOutcome o = sh(c.args);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.err, "solwave: " + c.where + ": error: not written: the output " + c.where +
                         " (the same file as " + c.also + ") is also an input\n");
    EXPECT_EQ(read_file(c.victim), before);
  }
}

// A full disk, made by a file size limit (no root, no tmpfs): what each
// command leaves ends with its last whole record.
CommandOutcome limited(const std::string& args, int bytes) {
  return run_shell("trap '' XFSZ; prlimit --fsize=" + std::to_string(bytes) + " " + kSolwave + " " +
                   args);
}

TEST(OutputLayer, AFullDiskLeavesWholeRecords) {
  if (!fs::exists("/usr/bin/prlimit")) GTEST_SKIP() << "prlimit (util-linux) is missing";
  const std::string out = dir() + "/full.out";
  const std::string whole = read_file(golden("all"));
  for (const std::string& args :
       {"run " + source_deck("all") + " -o " + out, "run " + source_deck("all") + " > " + out}) {
    SCOPED_TRACE(args);
    fs::remove(out);
    const CommandOutcome o = limited(args, 100000);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("File too large"), std::string::npos) << o.err;
    const std::string cut = read_file(out);
    ASSERT_FALSE(cut.empty());
    EXPECT_LT(cut.size(), 100000u);
    EXPECT_EQ(cut.back(), '\n');
    EXPECT_EQ(whole.compare(0, cut.size(), cut), 0);
    // diff calls it cut, not damaged.
    const CommandOutcome d = sh("diff " + out + " " + golden("all"));
    EXPECT_EQ(d.status, 1) << d.err;
  }
  // Cards of column binary (160 bytes, no line ends): whole cards.
  const std::string cards = dir() + "/full.bin";
  fs::remove(cards);
  EXPECT_EQ(limited("cards convert --to column-binary -o " + cards + " " + source_deck("all"), 1000)
                .status,
            2);
  EXPECT_EQ(fs::file_size(cards) % 160, 0u);
  // A figure: whole or nothing.
  const std::string svg = dir() + "/full.svg";
  write_file(svg, "an earlier figure\n");
  EXPECT_EQ(limited("plot -o " + svg + " " + source_deck("fig06"), 10000).status, 2);
  EXPECT_EQ(fs::file_size(svg), 0u);
  // The CSV of diff: whole rows.
  const std::string csv = dir() + "/full.csv";
  fs::remove(csv);
  EXPECT_EQ(limited("diff --all --csv " + csv + " " + golden("all") + " " + golden("fig04") +
                        " >/dev/null",
                    5000)
                .status,
            2);
  const std::string rows = read_file(csv);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back(), '\n');
}

TEST(OutputLayer, AFullStandardOutputIsToldInTheSystemsWords) {
  const CommandOutcome o =
      sh("diff --all " + golden("fig06") + " " + golden("fig04") + " >/dev/full");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "solwave: <stdout>: error: cannot write the report: No space left on device\n");
}

TEST(OutputLayer, PunchFollowsADanglingLinkAsRunDoes) {
  const std::string target = dir() + "/punched.deck", link = dir() + "/punched-link.deck";
  fs::remove(target);
  fs::remove(link);
  fs::create_symlink(target, link);
  EXPECT_EQ(sh("punch --kmax 10 --iprint 5 -o " + link).status, 0);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(sh("check -q " + target).status, 0);
}

TEST(Messages, ControlCharactersNeverReachTheTerminal) {
  const std::string bad = dir() + "/bad\nname\x1b[31m.deck";
  write_file(bad, "       .0x\n");
  const std::string shown = dir() + "/bad\\x0aname\\x1b[31m.deck";
  const std::string quoted = "'" + bad + "'";
  for (const std::string& command : {"run", "check", "plot", "analyze", "animate",
                                     // A card of text draws as it is; as EBCDIC it is cut.
                                     "cards show --cards ebcdic"}) {
    SCOPED_TRACE(command);
    const CommandOutcome o = sh(command + " " + quoted + " 2>&1 >/dev/null");
    EXPECT_FALSE(has_control(o.out)) << o.out;
    EXPECT_NE(o.out.find(shown), std::string::npos) << o.out;
  }
  for (const std::string& args :
       {"run --threads $'1\\n\\033[2J' " + source_deck("fig06"),
        "diff --tol $'\\033[31m' " + golden("fig06") + " " + golden("fig06"),
        "diff --run $'1\\n' " + golden("fig06") + " " + golden("fig06"),
        "plot --run $'\\0332' " + source_deck("fig06"),
        "plot --particles $'1:\\n2' " + source_deck("fig06"),
        "animate --particles $'\\a1:2' " + source_deck("fig06"), std::string("$'chek\\033[2J'"),
        std::string("run --$'bogus\\033[2J'"), "run --threads=$'x\\ny' " + source_deck("fig06")}) {
    SCOPED_TRACE(args);
    const CommandOutcome o = run_shell("bash -c \"" + kSolwave + " " + args + "\" 2>&1");
    EXPECT_EQ(o.status, 2);
    EXPECT_FALSE(has_control(o.out)) << o.out;
    EXPECT_EQ(std::count(o.out.begin(), o.out.end(), '\n'), 1) << o.out;
  }
}

TEST(Messages, ALongValueIsCutAndItsLengthSaid) {
  const std::string value(100000, '7');
  const CommandOutcome o = solwave({"run", "--threads", value + "x"});
  EXPECT_EQ(o.status, 2);
  EXPECT_LT(o.err.size(), 1000u);
  EXPECT_NE(o.err.find("... (100001 bytes)"), std::string::npos) << o.err.substr(0, 400);
  const CommandOutcome option = solwave({"run", "--" + value});
  EXPECT_EQ(option.status, 2);
  EXPECT_LT(option.err.size(), 1000u) << option.err.substr(0, 400);
}

TEST(Messages, APrintoutsBytesAreQuotedOnceByEveryCommand) {
  const std::string printout = dir() + "/bytes.out";
  std::string text = read_file(golden("fig06"));
  text.replace(text.find("   0.00000"), 3, std::string("\x00\x01\xff", 3));
  write_file(printout, text);
  for (const std::string& command : {"plot", "analyze", "animate"}) {
    SCOPED_TRACE(command);
    const CommandOutcome o = sh(command + " " + printout + " >/dev/null");
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("\\x00\\x01\\xff"), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("\\x5c"), std::string::npos) << o.err;
  }
}

}  // namespace
}  // namespace solwave::test
