// `solwave diff [--tol X] [--run R|A:B] [--all] [--csv FILE] [--quiet] A B`:
// two printouts compared as tables (tools/printout_diff.hpp), streamed.
// Exit 0 the same, 1 they differ, 2 trouble.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "command_io/output_file.hpp"
#include "command_io/output_stream.hpp"
#include "cli/option_checks.hpp"
#include "fortran_io/deck_error.hpp"
#include "printout/printout_stream.hpp"
#include "tools/printout_diff.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::DeckOpenError;
using command_io::DeckReadError;
using command_io::diagnose;
using command_io::exit_status;
using command_io::OutputFile;
using command_io::OutputFileError;
using command_io::OutputStream;

namespace {

struct DiffCommandOptions {
  std::string a, b, run, csv;
  tools::DiffOptions diff;
  bool quiet = false;
};

// --run R or A:B into the options; false after a message.
bool parse_runs(const std::string& text, tools::DiffOptions& diff) {
  if (text.empty()) return true;
  auto whole = [](std::string_view part, int& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return error == std::errc() && end == part.data() + part.size() && value >= 1;
  };
  const std::size_t colon = text.find(':');
  const bool ok = colon == std::string::npos
                      ? whole(text, diff.run_a) && (diff.run_b = diff.run_a, true)
                      : whole(std::string_view(text).substr(0, colon), diff.run_a) &&
                            whole(std::string_view(text).substr(colon + 1), diff.run_b);
  if (!ok)
    diagnose(
        "error: --run \"{}\" is not allowed: a run number is a whole number from 1, or "
        "A:B, run A of the first printout and run B of the second (see 'solwave diff "
        "--help')",
        fio::printable(text));
  return ok;
}

int diff_command(const DiffCommandOptions& options) {
  if (options.a == "-" && options.b == "-") {
    diagnose("diff: error: only one of the printouts can be standard input");
    return 2;
  }
  tools::DiffOptions diff = options.diff;
  if (!parse_runs(options.run, diff)) return 2;

  // Both outputs through the output layer (output_file.hpp): refused when
  // an input, locked, and the CSV left as it was until its first row (or
  // the diff's end): a diff that fails first does not empty it. --csv -
  // is standard output, and the report is then left out.
  const bool csv_on_stdout = options.csv == "-";
  const bool report_wanted = !options.quiet && !csv_on_stdout;
  std::optional<OutputFile> report_file, csv_file;
  try {
    if (report_wanted) report_file.emplace("-", std::vector{options.a, options.b}, "the report");
    if (!options.csv.empty())
      csv_file.emplace(options.csv, std::vector{options.a, options.b}, "the differences");
  } catch (const OutputFileError& error) {
    diagnose("{}: error: {}", error.where(), error.what());
    return 2;
  }

  std::optional<DeckInput> a, b;
  for (auto [input, path] : {std::pair{&a, &options.a}, std::pair{&b, &options.b}}) {
    try {
      input->emplace(*path);
    } catch (const DeckOpenError& error) {
      std::string message = error.what();
      // DeckInput speaks of decks; diff reads printouts.
      for (const char* word : {"the deck", "a file of cards"}) {
        const std::size_t at = message.find(word);
        if (at != std::string::npos)
          message.replace(at, std::strlen(word),
                          std::strcmp(word, "the deck") == 0 ? "the printout" : "a printout");
      }
      diagnose("{}: error: {}", command_io::input_name(*path), message);
      return 2;
    }
  }

  std::optional<OutputStream> csv, report_stream;
  if (csv_file) {
    csv.emplace(*csv_file, std::string(tools::kDiffCsvHeader) + "\n");
    diff.csv = &*csv;
  }
  if (report_file) report_stream.emplace(*report_file);
  std::ostream null_stream(nullptr);
  std::ostream& report = report_stream ? static_cast<std::ostream&>(*report_stream) : null_stream;

  printout::PrintoutStream sa(a->stream(), a->name()), sb(b->stream(), b->name());
  bool same = false;
  bool compared = false;
  try {
    same = tools::diff_printouts(sa, sb, diff, report);
    compared = true;
  } catch (const printout::PrintoutError& error) {
    diagnose("{}", error.what());
  } catch (const tools::DiffError& error) {
    diagnose("{}: error: {}", error.where(), error.what());
  } catch (const DeckReadError& error) {
    diagnose("error: cannot read a printout: {}", error.what());
  }
  // Each output closed, its write error told once (the system's words).
  bool written = true;
  for (OutputStream* stream : {report_stream ? &*report_stream : nullptr, csv ? &*csv : nullptr}) {
    if (!stream) continue;
    try {
      stream->close(compared);
    } catch (const OutputFileError& error) {
      diagnose("{}: error: {}", error.where(), error.what());
      written = false;
    }
  }
  if (!compared || !written) return 2;
  return exit_status(same ? 0 : 1);
}

}  // namespace

void add_diff_command(CLI::App& app, int& status) {
  auto options = std::make_shared<DiffCommandOptions>();
  CLI::App* diff =
      app.add_subcommand("diff",
                         "compare two printouts as tables: runs, timesteps, particles, values");
  diff->add_option("A", options->a,
                   "a printout of either dialect, one rendered by run --carriage asa, or a "
                   "run --format csv table (- for standard input)")
      ->required();
  diff->add_option("B", options->b, "the printout to compare it with")->required();
  diff->add_option("--tol", options->diff.tolerance,
                   "absolute tolerance: numbers this close are the same (default 0)")
      ->option_text("X")
      ->check(non_negative_real("the tolerance"));
  diff->add_option("--run", options->run,
                   "compare run R of both, or run A of the first with run B of the second")
      ->option_text("R|A:B");
  diff->add_flag("--all", options->diff.all, "list every differing value, not only the first");
  diff->add_option("--csv", options->csv,
                   "write every differing value to FILE as CSV "
                   "(run_a,run_b,table,timestep,particle,a,b,difference); an existing FILE is "
                   "overwritten, an input refused; - is standard output, instead of the report")
      ->option_text("FILE");
  diff->add_flag("-q,--quiet", options->quiet, "print nothing; only the exit status tells");
  diff->footer(
      "Exit status: 0 the same (within --tol), 1 they differ (a printout cut short "
      "never is the same as a whole one), 2 trouble (a file that cannot be read, is "
      "not a printout or is damaged, a report that cannot be written).");
  diff->callback([options, &status] { status = diff_command(*options); });
}

}  // namespace solwave::cli
