// `solwave punch [VALUES] [-o FILE]` or `solwave punch SPEC [-o FILE]`:
// punches a deck (tools/punch.hpp), checks it as `solwave check`
// would, and writes it only if check finds no error:
//   0  written, and check finds nothing;
//   1  written, with check's warnings (e.g. an unstable DT);
//   2  refused, nothing written and an existing FILE untouched: a value that
//      does not fit its field, a bad spec, a deck check calls an error
//      (IPRINT = 0), an -o that is also the spec, or a failed write.
// FILE is written through the output layer of every command
// (command_io/output_file.hpp): refused when it is the spec, locked, left
// as it was until the deck is whole in memory and checked, then written in
// place a card at a time; a write that fails leaves whole cards only.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/card_media_options.hpp"
#include "cli/command_options.hpp"
#include "cli/commands.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "command_io/output_file.hpp"
#include "fortran_io/deck_error.hpp"
#include "tools/deck_check.hpp"
#include "tools/punch.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::DeckOpenError;
using command_io::DeckReadError;
using command_io::diagnose;
using command_io::diagnostic_stream;
using command_io::OutputFile;
using command_io::OutputFileError;

namespace {

// A spec is a page of values; one larger than this is not a spec (and
// /dev/zero must end).
constexpr std::size_t kSpecLimit = 1 << 20;

struct PunchOptions {
  std::string spec;  // a file, or "" for the values below
  std::string output = "-";
  tools::DeckSpec deck;  // the constants
  tools::RunSpec run;    // the one run of the options
  bool values_given = false;
  std::string list_error;  // a --left or --right argument with an empty value
};

// where: a place as messages name it (quoted where it came from).
int fail(const std::string& where, const std::string& message) {
  diagnose("{}: error: {}", where.empty() ? "punch" : where, message);
  return 2;
}

// "1,,2" or "1,2," is an error: CLI11 would drop the empty value and shift
// the rest to other particles.
std::optional<std::vector<std::string>> split_values(const std::vector<std::string>& arguments,
                                                     const std::string& option,
                                                     std::string& error) {
  std::vector<std::string> values;
  for (const std::string& argument : arguments) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = argument.find(',', start);
      const std::string value = argument.substr(start, comma - start);
      if (value.find_first_not_of(" \t") == std::string::npos) {
        if (error.empty())
          error = fmt::format("{} \"{}\": value {} is empty; give 0 for a particle at rest", option,
                              fio::printable(argument), values.size() + 1);
        return std::nullopt;
      }
      values.push_back(value);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return values;
}

bool read_spec_text(const std::string& path, std::string& text, int& status) {
  try {
    DeckInput input(path);
    std::istream& in = input.stream();
    char buffer[4096];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      text.append(buffer, static_cast<std::size_t>(in.gcount()));
      if (text.size() > kSpecLimit) {
        status =
            fail(command_io::input_name(path),
                 fmt::format("the spec is larger than {} bytes: not a punch spec", kSpecLimit));
        return false;
      }
    }
  } catch (const DeckOpenError& error) {
    std::string message = error.what();
    const std::string deck = "the deck";
    for (std::size_t at; (at = message.find(deck)) != std::string::npos;)
      message.replace(at, deck.size(), "the spec");
    const std::string cards = "a file of cards";
    if (std::size_t at = message.find(cards); at != std::string::npos)
      message.replace(at, cards.size(), "a spec file");
    status = fail(command_io::input_name(path), message);
    return false;
  } catch (const DeckReadError& error) {
    status =
        fail(command_io::input_name(path), fmt::format("cannot read the spec: {}", error.what()));
    return false;
  }
  return true;
}

// Writes the deck's records to out and closes it; false after a message.
bool write_deck(OutputFile& out, const std::vector<std::string>& records) {
  try {
    for (const std::string& record : records)
      if (!out.write_record(record)) break;
    out.close(true);
    return true;
  } catch (const OutputFileError& error) {
    fail(error.where(), error.what());
    return false;
  }
}

int punch_command(PunchOptions& options) {
  if (!options.list_error.empty()) return fail("punch", options.list_error);
  tools::DeckSpec spec;
  if (!options.spec.empty() && options.values_given)
    return fail("punch", "give the values in the spec file or as options, not both");
  // Opened (not emptied) and refused when it is the spec, by any path and
  // on standard output too, before anything is read or written.
  std::optional<OutputFile> out;
  try {
    out.emplace(options.output,
                options.spec.empty() ? std::vector<std::string>{}
                                     : std::vector<std::string>{options.spec},
                "the deck");
  } catch (const OutputFileError& error) {
    return fail(error.where(), error.what());
  }
  const std::string& name = out->name();
  try {
    if (!options.spec.empty()) {
      std::string text;
      int status = 0;
      if (!read_spec_text(options.spec, text, status)) return status;
      spec = tools::read_spec(text, command_io::input_name(options.spec));
    } else {
      spec = options.deck;
      spec.runs.push_back(options.run);
    }
    const std::string deck = tools::punch_deck(spec);

    // What check says of it, before anything is written: the program's
    // limits and an unstable time step are punched and reported; a deck
    // check calls an error (IPRINT = 0) is refused.
    std::istringstream punched(deck);
    std::ostringstream listing, diagnostics;
    tools::CheckOptions check;
    check.listing = false;
    const tools::CheckResult result = tools::check_deck(punched, name, check, listing, diagnostics);
    if (result.status() == 2) {
      diagnostic_stream() << diagnostics.str() << std::flush;
      return fail(name, options.output == "-"
                            ? std::string("the deck is refused: solwave run would stop at the "
                                          "error above; nothing is written")
                            : fmt::format("the deck is refused: solwave run would stop at the "
                                          "error above; nothing is written, and {} is left as "
                                          "it was",
                                          name));
    }
    // --cards: the deck on its medium (text unless asked otherwise).
    if (!write_deck(*out, punch_media(deck, name))) return 2;
    diagnostic_stream() << diagnostics.str() << std::flush;
    return result.status();
  } catch (const tools::PunchError& error) {
    return fail(error.where(), error.what());
  }
}

}  // namespace

void add_punch_command(CLI::App& app, int& status) {
  auto options = std::make_shared<PunchOptions>();
  CLI::App* punch = app.add_subcommand(
      "punch", "write a correctly punched deck from named values or a spec file (YAML/JSON)");
  punch
      ->add_option("SPEC", options->spec,
                   "a spec file of runs (YAML or JSON); absent: one run from the options")
      ->option_text("FILE");
  add_output_option(*punch, options->output, "the deck",
                    " (only once the deck is punched, checked and whole); - or absent: standard "
                    "output");
  auto value = [&](const std::string& name, std::string& target, const std::string& help) {
    punch->add_option(name, target, help)
        ->option_text("DECIMAL")
        ->each([options](const std::string&) { options->values_given = true; });
  };
  auto run_value = [&](const std::string& name, std::optional<std::string>& target,
                       const std::string& help, const char* placeholder) {
    punch
        ->add_option_function<std::string>(
            name,
            [options, &target](const std::string& text) {
              target = text;
              options->values_given = true;
            },
            help)
        ->option_text(placeholder);
  };
  value("--mass", options->deck.mass, "MASS, m (default .01)");
  value("--g", options->deck.g, "G, gravity (default 0)");
  value("--alpha", options->deck.alpha, "ALPHA, damping (default 0)");
  value("--dx", options->deck.dx, "DX, the segment length (default .02)");
  value("--t0", options->deck.t0, "T0, the reference tension (default 10)");
  run_value("--n", options->run.n, "N, the number of particles n+1 (default 101)", "INTEGER");
  run_value("--iten", options->run.iten, "ITEN, the tension formula 1 or 2 (default 1)", "INTEGER");
  run_value("--dt", options->run.dt, "DT, the time step (default .001)", "DECIMAL");
  run_value("--eps", options->run.eps, "EPS, the nonlinearity (default 0)", "DECIMAL");
  run_value("--kmax", options->run.kmax, "KMAX, the number of timesteps", "INTEGER");
  run_value("--iprint", options->run.iprint, "IPRINT, print every IPRINT-th timestep (not 0)",
            "INTEGER");
  run_value("--jv", options->run.jv, "JV (default: 1 + the number of --left values)", "INTEGER");
  run_value("--jv2", options->run.jv2,
            "JV2 (default: 101 - the number of --right values; at least 2)", "INTEGER");
  auto list = [&](const std::string& name,
                  std::optional<std::vector<std::string>> tools::RunSpec::*target,
                  const std::string& help) {
    punch
        ->add_option_function<std::vector<std::string>>(
            name,
            [options, name, target](const std::vector<std::string>& arguments) {
              if (auto values = split_values(arguments, name, options->list_error))
                options->run.*target = *values;
              options->values_given = true;
            },
            help)
        ->option_text("V,...");
  };
  list("--left", &tools::RunSpec::left,
       "v1,v2,...: initial velocities from the left end, V(2..JV), P1, P2, ...");
  list("--right", &tools::RunSpec::right,
       "...,v98,v99: initial velocities ending at v99, V(JV2..100), at most 99; the right end "
       "only for N = 101 (for another N give them with --left and zeros before)");
  add_card_punch_options(*punch);
  punch->footer(
      "Exit status: 0 written and clean; 1 written, with check's warnings of the values (e.g. "
      "an unstable DT); 2 refused, nothing written and FILE left as it was: a value that does "
      "not fit its field, a bad spec, a deck check calls an error (IPRINT = 0), an -o that is "
      "the spec, or a failed write.");
  punch->callback([options, &status] { status = punch_command(*options); });
}

}  // namespace solwave::cli
