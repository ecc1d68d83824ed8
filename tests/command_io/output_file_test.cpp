// The output layer of every command (command_io/output_file.hpp): whole
// records after a write that fails part way, a document whole or empty,
// nothing emptied before the first record, the lock, the same-file rule.
#include "command_io/output_file.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "support/files.hpp"

namespace solwave::command_io {
namespace {

namespace fs = std::filesystem;
using test::read_file;

std::string path(const std::string& name) {
  return test::scratch_dir("solwave-command-io") + "/" + name;
}

void write_file(const std::string& where, const std::string& text) {
  std::ofstream(where, std::ios::binary) << text;
}

// Runs body in a child whose files may grow to limit bytes (a full disk
// without a disk: a write past the limit is cut short, the next fails with
// EFBIG); the child's exit status, 0 when body returned true.
int with_file_size_limit(rlim_t limit, const std::function<bool()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit size{limit, limit};
    setrlimit(RLIMIT_FSIZE, &size);
    _exit(body() ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(OutputFile, AWriteThatFailsPartWayIsTakenBackToTheLastWholeLine) {
  const std::string out = path("lines.txt");
  fs::remove(out);
  const int status = with_file_size_limit(1000, [&] {
    OutputFile file(out, {}, "the printout");
    const std::string record = std::string(32, 'x') + "\n";  // 33 bytes
    for (int i = 0; i < 100; ++i) std::fwrite(record.data(), 1, record.size(), file.file());
    if (file.error() != EFBIG) return false;
    try {
      file.close(true);
    } catch (const OutputFileError& error) {
      return std::string(error.what()) == "cannot write the printout: File too large";
    }
    return false;
  });
  EXPECT_EQ(status, 0);
  const std::string text = read_file(out);
  EXPECT_EQ(text.size(), 1000u / 33 * 33);  // 30 whole lines, not 1000 bytes
  EXPECT_EQ(text.back(), '\n');
}

TEST(OutputFile, RecordsWithoutLineEndsAreTakenBackWhole) {
  const std::string out = path("cards.bin");
  fs::remove(out);
  const int status = with_file_size_limit(1000, [&] {
    OutputFile file(out, {}, "the deck");
    const std::string card(160, '\n');  // column binary may hold any byte
    for (int i = 0; i < 10; ++i)
      if (!file.write_record(card)) return file.error() == EFBIG;
    return false;
  });
  EXPECT_EQ(status, 0);
  EXPECT_EQ(fs::file_size(out), 6u * 160);
}

TEST(OutputFile, ADocumentIsWholeOrEmpty) {
  const std::string out = path("figure.svg");
  write_file(out, "an earlier figure\n");
  const int status = with_file_size_limit(1000, [&] {
    OutputFile file(out, {}, "the figure", Records::document);
    const std::string svg = "<svg>\n" + std::string(2000, 'x') + "\n</svg>\n";
    std::fwrite(svg.data(), 1, svg.size(), file.file());
    return file.error() == EFBIG;
  });
  EXPECT_EQ(status, 0);
  EXPECT_EQ(fs::file_size(out), 0u);
  // A document begun and then abandoned (close(false)) is not left cut.
  {
    OutputFile file(out, {}, "the figure", Records::document);
    std::fputs("<svg>\n<g>\n", file.file());
    file.close(false);
  }
  EXPECT_EQ(fs::file_size(out), 0u);
}

TEST(OutputFile, NothingIsEmptiedBeforeTheFirstWholeRecord) {
  const std::string out = path("kept.txt");
  write_file(out, "kept\n");
  {
    OutputFile file(out, {}, "the table");
    std::fputs("no line end yet", file.file());
    EXPECT_FALSE(file.written());
    EXPECT_EQ(read_file(out), "kept\n");
    file.close(false);
  }
  EXPECT_EQ(read_file(out), "no line end yet");  // close writes the last line
  write_file(out, "kept\n");
  OutputFile(out, {}, "the table").close(false);
  EXPECT_EQ(read_file(out), "kept\n");
  OutputFile(out, {}, "the table").close(true);
  EXPECT_EQ(read_file(out), "");
}

TEST(OutputFile, AFileAnotherWriterLocksIsRefused) {
  const std::string out = path("locked.txt");
  write_file(out, "the first writer's\n");
  const int fd = open(out.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  try {
    OutputFile file(out, {}, "the differences");
    ADD_FAILURE() << "not refused";
  } catch (const OutputFileError& error) {
    EXPECT_EQ(error.where(), out);
    EXPECT_STREQ(error.what(),
                 "not written: another process is writing it (it holds a lock on it)");
  }
  close(fd);
  EXPECT_EQ(read_file(out), "the first writer's\n");
}

TEST(OutputFile, AnInputIsRefusedByAnyPath) {
  const std::string in = path("input.deck");
  write_file(in, "a deck\n");
  const std::string link = path("input-link.deck");
  fs::remove(link);
  fs::create_symlink(in, link);
  try {
    OutputFile file(link, {in}, "the deck");
    ADD_FAILURE() << "not refused";
  } catch (const OutputFileError& error) {
    EXPECT_EQ(std::string(error.what()), "not written: the output " + link + " (the same file as " +
                                             in + ") is also an input");
  }
  EXPECT_EQ(read_file(in), "a deck\n");
}

TEST(OutputFile, ADanglingLinkMakesItsTarget) {
  const std::string target = path("target.txt"), link = path("dangling.txt");
  fs::remove(target);
  fs::remove(link);
  fs::create_symlink(target, link);
  {
    OutputFile file(link, {}, "the deck");
    std::fputs("a card\n", file.file());
    file.close(true);
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_file(target), "a card\n");
  // A link to a directory that is not there is refused before anything.
  const std::string nowhere = path("to-nowhere.txt");
  fs::remove(nowhere);
  fs::create_symlink(path("no-such-directory/x.txt"), nowhere);
  EXPECT_THROW(OutputFile(nowhere, {}, "the deck"), OutputFileError);
}

TEST(OutputFile, ItsNameIsQuotedAsMessagesQuoteIt) {
  EXPECT_EQ(output_name("-"), "<stdout>");
  EXPECT_EQ(output_name("bad\nname\x1b[31m.out"), "bad\\x0aname\\x1b[31m.out");
}

}  // namespace
}  // namespace solwave::command_io
