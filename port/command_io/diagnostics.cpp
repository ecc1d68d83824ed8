#include "command_io/diagnostics.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <new>
#include <streambuf>

#include "quoting/printable.hpp"

namespace solwave::command_io {
namespace {

bool lost = false;
std::ostream* flushed_first = nullptr;

void flush_output() {
  if (flushed_first) flushed_first->flush();
  std::fflush(stdout);
}

// Writes all of text to descriptor 2, or remembers that it could not.
void write_all(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(STDERR_FILENO, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      lost = true;
      return;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Collects a line, then writes it whole, "solwave: " before it. A line
// starts the stream, and after each '\n', and after each '\r', which
// rewrites a terminal's line in place (a library's progress line).
class LineBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    if (line_start_ && ch != '\r') line_.append("solwave: ");
    if (ch == '\n' || ch == '\r') line_.push_back(ch);
    else line_.append(quoting::without_controls(std::string_view(&ch, 1)));
    line_start_ = ch == '\n' || ch == '\r';
    if (ch == '\n') flush_line();
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) overflow(traits_type::to_int_type(s[i]));
    return n;
  }
  int sync() override {
    if (!line_.empty()) flush_line();
    return 0;
  }

 private:
  void flush_line() {
    flush_output();
    write_all(line_);
    line_.clear();
  }
  std::string line_;
  bool line_start_ = true;
};

}  // namespace

void diagnose_line(std::string_view text) {
  flush_output();
  try {
    std::string line;
    line.reserve(text.size() + 10);
    line.append("solwave: ").append(quoting::without_controls(text)).push_back('\n');
    write_all(line);
  } catch (const std::bad_alloc&) {
    // Out of memory: the same line in three writes, from what is there.
    write_all("solwave: ");
    write_all(text);
    write_all("\n");
  }
}

std::ostream& diagnostic_stream() {
  static LineBuffer buffer;
  static std::ostream stream(&buffer);
  return stream;
}

void flush_before_messages(std::ostream* stream) { flushed_first = stream; }

bool diagnostics_lost() { return lost; }

int exit_status(int status) { return lost && (status == 0 || status == 1) ? 2 : status; }

}  // namespace solwave::command_io
