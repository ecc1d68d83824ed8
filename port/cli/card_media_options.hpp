// The card media of every command that reads a deck (run, check, plot,
// analyze) and of punch's output: the options --cards and --keypunch, the
// deck opened through the media layer (cards/card_media.hpp), the note
// that says which medium auto-detection took, and a bad field's message
// with the punches of its column under the other keypunch tables.
//
// A command line runs one command and reads one deck, so the choice and
// the open medium are the process's, set by the chosen command's options:
// that keeps each command's own code to the lines that register the
// options and open its deck here.
#pragma once

#include <CLI/CLI.hpp>

#include <istream>
#include <string>
#include <vector>

#include "cards/card_media.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "printout/printout_reader.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::DeckReadError;

struct CardMediaChoice {
  cards::Format format = cards::Format::automatic;
  cards::Keypunch keypunch = cards::Keypunch::ibm029;
};
CardMediaChoice& card_media_choice();

// --cards auto|text|image|ebcdic|column-binary|simh-cbn|simh-bcd (default
// auto) and --keypunch 029|026-fortran|026-commercial (default 029).
void add_card_media_options(CLI::App& command);
// punch: --cards FORMAT (default text) and --keypunch for the deck written.
void add_card_punch_options(CLI::App& punch);

// The deck's text cards, read through its medium; a note goes to standard
// error when auto-detection took a medium other than text. The stream
// throws fio::DeckError at a bad record and DeckReadError where a read fails.
std::istream& card_media_stream(DeckInput& deck);

// error.what(), and when the column of the error was punched on a medium
// of punches and another keypunch table reads those punches otherwise, what
// it reads there: the 026/029 "+" pitfall.
std::string explain_card_error(const fio::DeckError& error);

// A stream for check's warnings and errors (lines "solwave: DECK:CARD:
// COLUMN: warning: ..."): each line goes to `to` with, for a deck of punches
// or EBCDIC, the punches of the column it names.
std::ostream& card_media_annotated(std::ostream& to);

// The cards of the deck after the program's STOP, read to its end and
// warned of as every command warns of them (tools/unread_cards.hpp); a read
// that fails there ends them quietly. Only for a deck in a regular file: from
// a pipe or a terminal the command would otherwise wait after the STOP.
void warn_of_cards_after_stop(fio::CardReader& cards);

// The text deck punch made, on the medium of --cards, a record a card (a
// line of text, or a card's bytes on a binary medium); throws
// tools::PunchError when a character has no code on it.
std::vector<std::string> punch_media(const std::string& text_deck, const std::string& name);

}  // namespace solwave::cli
