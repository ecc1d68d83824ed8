// What `solwave plot` and `solwave analyze` share: opening their input (a
// deck or a printout) as `run` opens a deck, streaming it into the
// command's sink, reporting every error and warning through diagnose(), and
// writing their output to a file or standard output.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/input_feed.hpp"
#include "analysis/plot_request.hpp"
#include "analysis/timeline.hpp"
#include "cli/card_media_options.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "command_io/output_file.hpp"
#include "fortran_io/deck_error.hpp"
#include "printout/printout_reader.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::DeckOpenError;
using command_io::DeckReadError;
using command_io::diagnose;
using command_io::diagnostic_stream;
using command_io::OutputFile;
using command_io::OutputFileError;

// The output of plot, analyze and animate: opened (and refused when it is
// the input itself) before the input is read, written whole at the end;
// a command that fails leaves an existing FILE as it was (output_file.hpp).
// false after a message.
inline bool open_output(std::optional<OutputFile>& out, const std::string& path,
                        const std::string& input, const std::string& what,
                        command_io::Records records = command_io::Records::lines) {
  try {
    out.emplace(path, std::vector<std::string>{input}, what, records);
    return true;
  } catch (const OutputFileError& error) {
    diagnose("{}: error: {}", error.where(), error.what());
    return false;
  }
}

// Writes bytes to out, whole records, and closes it. Returns 0, or 2 after
// a message.
inline int write_output(OutputFile& out, std::string_view bytes) {
  try {
    // A failed write is told by close(), which has taken it back to the
    // last whole record (or, for a document, to nothing).
    std::fwrite(bytes.data(), 1, bytes.size(), out.file());
    out.close(true);
  } catch (const OutputFileError& error) {
    diagnose("{}: error: {}", error.where(), error.what());
    return 2;
  }
  return 0;
}

// Opens the input, feeds it to sink and then calls finish(name, warn),
// which returns the exit status; an error of the input, of the sink or of
// finish becomes a message and status 2. warn(TEXT) says
// "solwave: NAME: warning: TEXT".
template <class Finish>
int stream_input(const std::string& path, const analysis::FeedOptions& options,
                 analysis::RunSink& sink, Finish&& finish) {
  const std::string shown = command_io::input_name(path);
  std::optional<DeckInput> input;
  try {
    input.emplace(path);
  } catch (const DeckOpenError& error) {
    diagnose("{}:0:0: error: {}", shown, error.what());
    return 2;
  }
  auto warn = [&](const std::string& text) { diagnose("{}: warning: {}", shown, text); };
  try {
    // A deck may be on any card medium (--cards); a printout reads as text.
    analysis::FeedOptions feed = options;
    if (input->regular_file()) feed.after_stop = warn_of_cards_after_stop;
    analysis::feed_input(card_media_stream(*input), input->name(), sink, feed, diagnostic_stream(),
                         warn);
    return finish(shown, warn);
  } catch (const fio::DeckError& error) {
    diagnose("{}", explain_card_error(error));
  } catch (const printout::PrintoutError& error) {
    diagnose("{}", error.what());
  } catch (const DeckReadError& error) {
    diagnose("{}: error: cannot read: {}", shown, error.what());
  } catch (const analysis::PlotError& error) {
    diagnose("{}: error: {}", shown, error.what());
  } catch (const analysis::AnalysisError& error) {
    diagnose("{}: error: {}", shown, error.what());
  }
  return 2;
}

}  // namespace solwave::cli
