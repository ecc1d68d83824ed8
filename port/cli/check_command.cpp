// `solwave check [--blank null|zero] [--quiet] [DECK]`: reads a deck as the
// program would, without running it; lists it and warns (tools/deck_check).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/card_media_options.hpp"
#include "cli/choice.hpp"
#include "cli/commands.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "command_io/output_file.hpp"
#include "command_io/output_stream.hpp"
#include "fortran_io/deck_error.hpp"
#include "tools/deck_check.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::DeckOpenError;
using command_io::DeckReadError;
using command_io::diagnose;
using command_io::diagnostic_stream;
using command_io::OutputFile;
using command_io::OutputFileError;
using command_io::OutputStream;

namespace {

struct CheckCommandOptions {
  std::string deck = "-";
  tools::CheckOptions check;
  bool quiet = false;
};

int check_command(const CheckCommandOptions& options) {
  std::optional<DeckInput> deck;  // read as `solwave run` reads it
  try {
    deck.emplace(options.deck);
  } catch (const DeckOpenError& error) {
    diagnose("{}:0:0: error: {}", command_io::input_name(options.deck), error.what());
    return 2;
  }
  tools::CheckOptions check = options.check;
  check.listing = !options.quiet;
  // The listing through the output layer: never into the deck itself
  // (`check d.deck >> d.deck`), a write error told in the system's words.
  std::optional<OutputFile> listing_file;
  try {
    if (check.listing) listing_file.emplace("-", std::vector{options.deck}, "the listing");
  } catch (const OutputFileError& error) {
    diagnose("{}: error: {}", error.where(), error.what());
    return 2;
  }
  std::optional<OutputStream> listing_stream;
  std::ostream null_stream(nullptr);
  if (listing_file) listing_stream.emplace(*listing_file);
  std::ostream& listing =
      listing_stream ? static_cast<std::ostream&>(*listing_stream) : null_stream;
  int status = 2;
  try {
    const tools::CheckResult result =
        tools::check_deck(card_media_stream(*deck), deck->name(), check, listing,
                          card_media_annotated(diagnostic_stream()));
    diagnostic_stream().flush();
    status = result.status();
  } catch (const DeckReadError& error) {
    listing.flush();
    diagnose("{}: error: cannot read the deck: {}", deck->name(), error.what());
  }
  if (listing_stream) {
    try {
      listing_stream->close(true);
    } catch (const OutputFileError& error) {
      diagnose("{}: error: {}", error.where(), error.what());
      return 2;
    }
  }
  return status;
}

}  // namespace

void add_check_command(CLI::App& app, int& status) {
  auto options = std::make_shared<CheckCommandOptions>();
  CLI::App* check = app.add_subcommand(
      "check",
      "read a deck as the program would, without running it: list every card and "
      "field, and warn about what may not be meant");
  check->add_option("DECK", options->deck, "card deck to check; - or absent: standard input")
      ->option_text("FILE");
  add_choice<fio::BlankMode>(*check, "--blank", options->check.blank,
                             {{"null", fio::BlankMode::null}, {"zero", fio::BlankMode::zero}},
                             "read blanks in numeric fields as run --blank would (default null)");
  add_card_media_options(*check);
  check->add_flag("-q,--quiet", options->quiet, "no listing: only the warnings and errors");
  check->footer("Exit status: 0 clean, 1 warnings, 2 an error (the deck cannot be run).");
  check->callback([options, &status] { status = check_command(*options); });
}

}  // namespace solwave::cli
