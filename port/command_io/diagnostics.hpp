// The one way solwave's command writes a message to standard error:
// "solwave: " and the text, one line. The text quotes what it did not
// write with quoting::printable; a control character that reached it
// unquoted all the same (a library's message) is written as \xNN, so that
// no message is two lines or sends an escape sequence to a terminal. The line is written with write(2)
// straight to descriptor 2. A write that fails (a full disk, a closed
// descriptor) is ignored, never thrown: a diagnostic must not crash the
// command, and there is nowhere left to report it. It is remembered, and
// the command then exits 2 where it would have exited 0 or 1
// (exit_status), since the user did not get every message.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

namespace solwave::command_io {

// Writes "solwave: TEXT\n". Standard output is flushed first (stdio's, and
// the stream flush_before_messages names), so that on a terminal every
// record printed before the message comes before it.
void diagnose_line(std::string_view text);

// The stream (an OutputStream on standard output) to flush before each
// message; nullptr: none.
void flush_before_messages(std::ostream* stream);

template <class... Args>
void diagnose(fmt::format_string<Args...> format, Args&&... args) {
  diagnose_line(fmt::format(format, std::forward<Args>(args)...));
}

// A stream for libraries that take an std::ostream& for their warnings and
// progress (core::run_deck, tools::check_deck), whose lines do not name the
// command: each line goes to standard error as diagnose_line writes it,
// "solwave: " before it, with the same guarantees. A line rewritten in
// place after '\r' gets "solwave: " after the '\r'.
std::ostream& diagnostic_stream();

// Whether some message could not be written.
bool diagnostics_lost();

// The command's exit status: status, or 2 if a message was lost and status
// is 0 or 1.
int exit_status(int status);

}  // namespace solwave::command_io
