// How every message quotes text it did not write: a file name, card text,
// a printout's record, an option's value, a spec's key. One form and one
// length limit, so that a message is one line that prints, whatever the
// bytes were, and a value of a megabyte is not echoed whole.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace solwave::quoting {

// How much of a text a message shows: the first kShownBytes bytes. A
// deck's card is 80 columns and a printout's record 133; a file's path is
// rarely longer.
constexpr std::size_t kShownBytes = 200;

// text as a message may quote it: a byte that is not printable ASCII (a
// control character, a NUL, a byte of a binary file or of UTF-8) and the
// backslash as \xNN, so that the message is one line, no escape sequence
// reaches a terminal, and what() is not cut short at a NUL. A text longer
// than kShownBytes is cut there and "... (N bytes)" says how long it was.
std::string printable(std::string_view text);

// The control characters of text (bytes below 0x20, and DEL) as \xNN, all
// else as it is: for a message already made, whose own bytes (UTF-8 such as
// "…", quoted text) must stay, in case some text reached it unquoted.
std::string without_controls(std::string_view text);

}  // namespace solwave::quoting
