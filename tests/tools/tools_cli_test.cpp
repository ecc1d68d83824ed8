// The tools as a user runs them: solwave check, punch, diff, run
// --carriage and card-image decks; their streams, files and exit status.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "support/command.hpp"
#include "support/files.hpp"

namespace {

const std::string kSource = SOLWAVE_SOURCE_DIR;
const std::string kSolwave = SOLWAVE_BINARY;

using Outcome = solwave::test::CommandOutcome;

using solwave::test::read_file;

std::string temp_path(const std::string& stem) {
  std::string path = testing::TempDir() + "solwave-tools-" + stem + "-XXXXXX";
  close(mkstemp(path.data()));
  return path;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

using solwave::test::solwave;

std::string deck(const std::string& name) { return kSource + "/decks/" + name + ".deck"; }
std::string golden(const std::string& dialect, const std::string& name) {
  return kSource + "/golden/" + dialect + "/" + name + ".out";
}

// --- check -----------------------------------------------------------------

TEST(CheckCommand, CleanDeck) {
  const Outcome o = solwave("check " + deck("fig06"));
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(o.out.substr(0, o.out.find('\n')),
            deck("fig06") + ": 6 cards, blanks in numeric fields ignored (--blank null)");
  EXPECT_NE(o.out.find("      N         I5     columns  1-5   \"  101\"  101\n"),
            std::string::npos);
  EXPECT_EQ(o.out.substr(o.out.size() - 21), "0 errors, 0 warnings\n");
}

TEST(CheckCommand, WarningsQuietAndStandardInput) {
  const Outcome o = solwave("check --quiet - < " + deck("implied-decimals"));
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.out, "");
  EXPECT_EQ(o.err.substr(0, o.err.find('\n')),
            "solwave: <stdin>:1:1: warning: MASS \"      1000\" in columns 1-10 has no decimal "
            "point: F10.5 reads it as 0.01, its last 5 digits being decimals; punch the point "
            "where it belongs");
}

TEST(CheckCommand, BlankZeroAndErrors) {
  // Under --blank zero the comma deck's IEND "1" (columns 7-11, the card
  // ending after it, padded to 80 columns) reads 10000, and check warns.
  const Outcome z = solwave("check -q --blank zero " + deck("commas"));
  EXPECT_EQ(z.status, 1);
  EXPECT_NE(z.err.find("commas.deck:2:7: warning: IEND \"1    \" in columns 7-11 reads 1 with "
                       "blanks ignored (--blank null, gfortran) but 10000 with blanks as zeros"),
            std::string::npos)
      << z.err;
  const std::string path = temp_path("bad.deck");
  write_file(path,
             "       .01        0.        0.       .02       10.\n  101    1    1\n"
             "      .001        0.    1   10    0\n    1    1  101\n\n\n");
  const Outcome e = solwave("check -q " + path);
  EXPECT_EQ(e.status, 2);
  EXPECT_EQ(e.err, "solwave: " + path +
                       ":3:31: error: IPRINT = 0: MOD(K,IPRINT) divides by zero after timestep "
                       "1, where the 1972 program dies; IPRINT must not be 0\n");
  // run agrees: it stops there with the same message.
  const Outcome r = solwave("run " + path);
  EXPECT_TRUE(fails_saying(r, e.err));
  unlink(path.c_str());
  const Outcome missing = solwave("check /nonexistent/x.deck");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err,
            "solwave: /nonexistent/x.deck:0:0: error: cannot open the deck: No such file or "
            "directory\n");
}

// --- punch -----------------------------------------------------------------

TEST(PunchCommand, FromValues) {
  const Outcome o = solwave(
      "punch --n 101 --eps .02 --dt .001 --kmax 300 --iprint 5 --left 60,50,40,30,20,10 "
      "--right 10,20,30,40,50,60");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(o.out,
            "       .01        0.        0.       .02       10.\n"
            "  101    1    1\n"
            "      .001       .02    1  300    5\n"
            "    1    7   95\n"
            "  60.  50.  40.  30.  20.  10.\n"
            "  10.  20.  30.  40.  50.  60.\n");
}

TEST(PunchCommand, ToAFileThatChecksAndRuns) {
  const std::string path = temp_path("fig02.deck");
  // Figure 2: v1..v5 = 40, eps = 0, dt = .001, KMAX 400, IPRINT 5.
  const Outcome o = solwave("punch --kmax 400 --iprint 5 --left 40,40,40,40,40 -o " + path);
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, "");
  EXPECT_EQ(read_file(path), read_file(deck("fig02")));
  EXPECT_EQ(solwave("check -q " + path).status, 0);
  EXPECT_EQ(solwave("run " + path).out, read_file(golden("gfortran", "fig02")));
  unlink(path.c_str());
}

// solwave punch ARGS refuses them with "solwave: punch: error: MESSAGE".
testing::AssertionResult punch_refuses(const std::string& args, const std::string& message) {
  return refused(solwave("punch " + args), "solwave: punch: error: " + message + "\n");
}

TEST(PunchCommand, Refused) {
  EXPECT_TRUE(punch_refuses("--n 123456 --kmax 1 --iprint 1",
                            "N = 123456 does not fit in I5 (5 columns), which holds -9999 to "
                            "99999"));
  EXPECT_TRUE(punch_refuses("--kmax 1 --iprint 1 --left 1234.5",
                            "v1 (V(2,2)) = 1234.5 does not fit in F5.0 (5 columns): it takes 6 "
                            "as \"1234.5\""));
  EXPECT_EQ(solwave("punch --iprint 1").err,
            "solwave: punch: error: KMAX is not given (kmax, or --kmax)\n");
}

TEST(PunchCommand, WarnsOfWhatCheckWarnsOf) {
  // DT = .006: c*DT/DX = sqrt(20)*.006/.02 = 1.342 (decks/unstable.deck's
  // values, whose run ends in asterisks).
  const Outcome o = solwave("punch --kmax 60 --iprint 4 --dt .006");
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.err.rfind("solwave: <stdout>:3:1: warning: unstable: with c*DT/DX = 1.342 (c = "
                        "sqrt(T0*DX/MASS) = 4.472), the scheme (2.2)-(2.3) multiplies the "
                        "shortest wave by ",
                        0),
            0u)
      << o.err;
  EXPECT_NE(o.out.find("      .006"), std::string::npos);
  // Punch runs nothing: its warnings say what run would do.
  const Outcome big = solwave("punch --kmax 1 --iprint 1 --n 600");
  EXPECT_EQ(big.status, 1);
  EXPECT_EQ(big.err.find("running it anyway"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("solwave run runs it all the same"), std::string::npos) << big.err;
}

TEST(PunchCommand, RefusedDecksAreNeverWritten) {
  const std::string path = temp_path("keep.deck");
  write_file(path, "a good deck\n");
  // IPRINT = 0 is an error of check (MOD(K,0)): status 2, the file as it was.
  const Outcome o = solwave("punch --kmax 10 --iprint 0 -o " + path);
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(read_file(path), "a good deck\n");
  EXPECT_NE(o.err.find(path + ":3:31: error: IPRINT = 0"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("solwave: " + path + ": error: the deck is refused"), std::string::npos)
      << o.err;
  const Outcome out = solwave("punch --kmax 10 --iprint 0");
  EXPECT_EQ(out.status, 2);
  EXPECT_EQ(out.out, "");
  // A warning is written, with status 1; a clean deck with 0; the deck is
  // written in place, no temporary file beside it.
  EXPECT_EQ(solwave("punch --kmax 60 --iprint 4 --dt .006 -o " + path).status, 1);
  EXPECT_NE(read_file(path).find("      .006"), std::string::npos);
  EXPECT_EQ(solwave("punch --kmax 10 --iprint 5 -o " + path).status, 0);
  EXPECT_EQ(solwave("check -q " + path).status, 0);
  const std::string directory = path.substr(0, path.rfind('/'));
  EXPECT_EQ(solwave::test::run_shell("ls -a " + directory + " | grep -c '^\\.solwave-punch-'").out,
            "0\n");
  // -o naming the spec, by another path: refused before anything is written.
  const std::string spec = temp_path("spec.yaml");
  write_file(spec, "kmax: 10\niprint: 5\n");
  const std::string other = directory + "/./" + spec.substr(spec.rfind('/') + 1);
  const Outcome same = solwave("punch " + spec + " -o " + other);
  EXPECT_EQ(same.status, 2);
  EXPECT_EQ(same.err, "solwave: " + other + ": error: not written: the output " + other +
                          " (the same file as " + spec + ") is also an input\n");
  EXPECT_EQ(read_file(spec), "kmax: 10\niprint: 5\n");
  unlink(spec.c_str());
  unlink(path.c_str());
}

TEST(PunchCommand, VelocityListsRefused) {
  EXPECT_TRUE(punch_refuses("--kmax 10 --iprint 5 --left 1,,2",
                            "--left \"1,,2\": value 2 is empty; give 0 for a particle at rest"));
  EXPECT_EQ(solwave("punch --kmax 10 --iprint 5 --right 1,2,").status, 2);
  // 100 right values would make JV2 = 1 and give the first to the fixed P0.
  std::string hundred = "1";
  for (int i = 2; i <= 100; ++i) hundred += "," + std::to_string(i);
  const Outcome many = solwave("punch --kmax 10 --iprint 5 --right " + hundred);
  EXPECT_EQ(many.status, 2);
  EXPECT_EQ(many.out, "");
  EXPECT_NE(many.err.find("100 right velocities (...v99) reach V(1,2), the velocity of P0"),
            std::string::npos)
      << many.err;
  EXPECT_EQ(solwave("punch --kmax 10 --iprint 5 --right " + hundred.substr(2)).status, 0);
}

TEST(PunchCommand, RightValuesOnAnotherN) {
  const Outcome o = solwave("punch --n 31 --kmax 10 --iprint 5 --right 10,20");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find(
                "<stdout>:6:1: warning: the second velocity READ fills V(JV2..100), "
                "P98..P99, whatever N is; on this string of N = 31 (P0..P30) its nonzero "
                "velocities go to P98..P99, all past P30, the fixed right end: they move nothing"),
            std::string::npos)
      << o.err;
}

TEST(ToolsPrimaryOutput, AFullDiskIsAnError) {
  const Outcome check = solwave("check " + deck("all") + " >/dev/full");
  EXPECT_EQ(check.status, 2);
  EXPECT_EQ(check.err,
            "solwave: <stdout>: error: cannot write the listing: No space left on device\n");
  const Outcome punch = solwave("punch --kmax 10 --iprint 5 >/dev/full");
  EXPECT_EQ(punch.status, 2);
  EXPECT_EQ(punch.err,
            "solwave: <stdout>: error: cannot write the deck: No space left on device\n");
  // A spec that is a directory or endless.
  EXPECT_EQ(solwave("punch /dev/zero").status, 2);
  EXPECT_EQ(solwave("punch " + kSource).err,
            "solwave: " + kSource +
                ": error: cannot read the spec: it is a directory, not a "
                "spec file\n");
}

TEST(ToolsHelp, PlaceholdersAndStatus) {
  const Outcome punch = solwave("punch --help");
  EXPECT_EQ(punch.status, 0);
  EXPECT_EQ(punch.out.find(" X "), std::string::npos) << punch.out;
  EXPECT_NE(punch.out.find("--kmax INTEGER"), std::string::npos) << punch.out;
  EXPECT_NE(punch.out.find("--dt DECIMAL"), std::string::npos) << punch.out;
  EXPECT_NE(punch.out.find("2 refused, nothing written"), std::string::npos) << punch.out;
  const Outcome check = solwave("check --help");
  EXPECT_NE(check.out.find("Exit status: 0 clean, 1 warnings, 2 an error"), std::string::npos);
}

TEST(PunchCommand, SpecFile) {
  const std::string spec = temp_path("fig04.yaml");
  write_file(spec,
             "dt: .001\nkmax: 350\niprint: 50\nleft: [40, 40, 40, 40, 40]\n"
             "runs:\n  - eps: .02\n  - eps: 0\n");
  const Outcome o = solwave("punch " + spec);
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, read_file(deck("fig04")));
  const Outcome both = solwave("punch " + spec + " --n 5");
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(both.err,
            "solwave: punch: error: give the values in the spec file or as options, not both\n");
  write_file(spec, "runs:\n  - kmax: 1\n    iprint: 1\n    tension: 2\n");
  const Outcome bad = solwave("punch " + spec);
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "solwave: " + spec +
                         ":4: error: unknown name \"tension\": a run names n, iten, dt, eps, kmax, "
                         "iprint, left, right, jv, jv2, chain\n");
  unlink(spec.c_str());
}

// --- diff ------------------------------------------------------------------

TEST(DiffCommand, SameAcrossDialects) {
  const Outcome o = solwave("diff " + golden("gfortran", "all") + " " + golden("f2c", "all"));
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out.substr(o.out.size() - 18), "the same printout\n");
  const Outcome q =
      solwave("diff --quiet " + golden("gfortran", "fig01") + " - < " + golden("f2c", "fig01"));
  EXPECT_EQ(q.status, 0);
  EXPECT_EQ(q.out, "");
}

TEST(DiffCommand, DifferAndTolerance) {
  const Outcome o =
      solwave("diff " + golden("gfortran", "fig04") + " " + golden("gfortran", "fig05"));
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.out.find("the first at timestep 50, P1 (Y(2)): -0.01620 vs -0.00237"),
            std::string::npos);
  EXPECT_EQ(solwave("diff -q --tol 1 " + golden("gfortran", "fig01") + " " +
                    golden("gfortran", "fig03"))
                .status,
            1);  // same tables, but the VELOCITIES differ by up to 50
  EXPECT_EQ(solwave("diff -q --tol 100 " + golden("gfortran", "fig01") + " " +
                    golden("gfortran", "fig03"))
                .status,
            0);
}

TEST(DiffCommand, Trouble) {
  const Outcome deck_given = solwave("diff " + deck("fig01") + " " + golden("gfortran", "fig01"));
  EXPECT_EQ(deck_given.status, 2);
  EXPECT_EQ(deck_given.err.substr(0, deck_given.err.find(" error:") + 7),
            "solwave: " + deck("fig01") + ":1: error:");
  const Outcome missing = solwave("diff /nonexistent/a.out " + golden("gfortran", "fig01"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err,
            "solwave: /nonexistent/a.out: error: cannot open the printout: No such "
            "file or directory\n");
  EXPECT_EQ(solwave("diff " + golden("gfortran", "fig01")).status, 2);  // B missing
  EXPECT_EQ(solwave("diff --tol -1 " + golden("gfortran", "fig01") + " " +
                    golden("gfortran", "fig01"))
                .status,
            2);
}

// --- run --carriage, card images --------------------------------------------

// POSIX asa(1), written out again here from its text: column 1 removed;
// '0' a newline first, '1' a form feed, '+' a carriage return for the
// previous newline (a space when first), anything else single spacing.
std::string asa(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  bool first = true;
  for (std::string line; std::getline(lines, line); first = false) {
    const char c = line.empty() ? ' ' : line[0];
    const std::string rest = line.empty() ? "" : line.substr(1);
    if (c == '+' && !first) out.back() = '\r';
    out += (c == '0' ? "\n" : c == '1' ? "\f" : "") + rest + "\n";
  }
  return out;
}

TEST(RunCarriage, AsaRendersColumnOne) {
  for (const char* name : {"fig06", "edges", "unstable"}) {
    SCOPED_TRACE(name);
    const Outcome o = solwave(std::string("run --carriage asa ") + deck(name));
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(o.out, asa(read_file(golden("gfortran", name))));
  }
  const Outcome fig06 = solwave("run --carriage asa " + deck("fig06"));
  EXPECT_EQ(fig06.out.substr(0, 13), "\f\n    N= 101 ");
  EXPECT_EQ(solwave("run --carriage none " + deck("fig06")).out,
            read_file(golden("gfortran", "fig06")));
  const std::string path = temp_path("asa.out");
  EXPECT_EQ(solwave("run --carriage asa --dialect f2c -o " + path + " " + deck("chain-iv")).status,
            0);
  EXPECT_EQ(read_file(path), asa(read_file(golden("f2c", "chain-iv"))));
  unlink(path.c_str());
  EXPECT_EQ(solwave("run --carriage lpt " + deck("fig06")).status, 2);
}

TEST(CardImageDecks, RunAndCheck) {
  // decks/all.deck as 80-byte records without line ends, and with "\r\n".
  std::istringstream lines(read_file(deck("all")));
  std::string images, crlf;
  int cards = 0;
  for (std::string line; std::getline(lines, line); ++cards) {
    images += line + std::string(80 - line.size(), ' ');
    crlf += line + "\r\n";
  }
  const std::string image_path = temp_path("all.cards"), crlf_path = temp_path("all-crlf.deck");
  write_file(image_path, images);
  write_file(crlf_path, crlf.substr(0, crlf.size() - 2));  // no line end after the last card
  const std::string expected = read_file(golden("gfortran", "all"));
  for (const std::string& path : {image_path, crlf_path}) {
    SCOPED_TRACE(path);
    const Outcome r = solwave("run " + path);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, expected);
    EXPECT_EQ(solwave("run --engine literal " + path).out, expected);
    EXPECT_EQ(solwave("check -q " + path).status, 0);
  }
  EXPECT_EQ(solwave("check " + image_path)
                .out.find(image_path + ": " + std::to_string(cards) +
                          " cards (80-byte card images), blanks"),
            0u);
  unlink(image_path.c_str());
  unlink(crlf_path.c_str());
}

}  // namespace
