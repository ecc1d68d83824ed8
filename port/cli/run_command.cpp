#include "cli/run_command.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/choice.hpp"
#include "cli/commands.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/printer.hpp"
#include "literal/solwave_literal.hpp"
#ifdef SOLWAVE_HAVE_CORE
#include "core/run_deck.hpp"
#endif

namespace solwave::cli {
namespace {

// Messages that are not about a card still use "solwave: WHERE: error: ...".
int fail(const std::string& where, const std::string& message) {
  std::fflush(stdout);
  fmt::print(stderr, "solwave: {}: error: {}\n", where, message);
  return 2;
}

}  // namespace

int run_command(const RunOptions& options) {
  const bool from_stdin = options.deck == "-";
  const std::string deck_name = from_stdin ? "<stdin>" : options.deck;

  std::ifstream file;
  if (!from_stdin) {
    file.open(options.deck, std::ios::binary);
    if (!file) return fail(deck_name + ":0:0", fmt::format("cannot open the deck: {}",
                                                            std::strerror(errno)));
  }
  std::istream& in = from_stdin ? std::cin : file;

  std::FILE* out = stdout;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out_file(nullptr, &std::fclose);
  const std::string out_name = options.output == "-" ? "<stdout>" : options.output;
  if (options.output != "-") {
    out_file.reset(std::fopen(options.output.c_str(), "w"));
    if (!out_file) return fail(out_name, fmt::format("cannot open for writing: {}",
                                                      std::strerror(errno)));
    out = out_file.get();
  }

  fio::CardReader cards(in, deck_name, options.blank);
  fio::Printer printer(options.dialect, out);
  try {
    try {
      if (options.engine == Engine::literal) {
        literal::run(cards, printer);
      } else {
#ifdef SOLWAVE_HAVE_CORE
        core::DeckOptions deck_options;
        deck_options.precision = options.double_precision ? core::Precision::double_precision
                                                          : core::Precision::single;
        deck_options.format = options.csv ? core::TableFormat::csv : core::TableFormat::printout;
        deck_options.energy = options.energy;
        deck_options.progress = isatty(STDERR_FILENO) != 0;
        core::run_deck(cards, printer, deck_options, std::cerr);
#else
        literal::run(cards, printer);
#endif
      }
    } catch (const fio::DeckError& error) {
      printer.flush();  // what was printed before the bad card is kept
      std::fflush(out);
      fmt::print(stderr, "solwave: {}\n", error.what());
      return 2;
    }
    printer.flush();
    if (out_file && std::fclose(out_file.release()) != 0)
      return fail(out_name, fmt::format("cannot write the printout: {}", std::strerror(errno)));
  } catch (const fio::OutputError& error) {
    return fail(out_name, error.what());
  }
  return 0;
}

void add_run_command(CLI::App& app, int& status) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "run a card deck and write its printout");
  run->add_option("DECK", options->deck, "card deck to run; - or absent: standard input");
  run->add_option("-o,--output", options->output, "write the printout to FILE")
      ->option_text("FILE");
  add_choice<Engine>(*run, "--engine", options->engine,
                     {{"core", Engine::core}, {"literal", Engine::literal}},
                     "core: the modern core (default); literal: the line-for-line translation");
  add_choice<fio::Dialect>(*run, "--dialect", options->dialect,
                           {{"gfortran", fio::Dialect::gfortran}, {"f2c", fio::Dialect::f2c}},
                           "whose runtime the printout imitates (default gfortran)");
  add_choice<fio::BlankMode>(*run, "--blank", options->blank,
                             {{"null", fio::BlankMode::null}, {"zero", fio::BlankMode::zero}},
                             "blanks in numeric fields: ignored (null, gfortran's default) or "
                             "zeros (zero, FORTRAN 66)");
  add_choice<bool>(*run, "--precision", options->double_precision,
                   {{"single", false}, {"double", true}},
                   "core engine: REAL (single, default) or DOUBLE PRECISION");
  add_choice<bool>(*run, "--format", options->csv, {{"printout", false}, {"csv", true}},
                   "core engine: the printout (default) or a CSV table "
                   "run,timestep,t,particle,x,y,v");
  run->add_flag("--energy", options->energy, "core engine: an energy line per printed timestep");
  run->callback([options, &status] {
    if (options->engine == Engine::literal &&
        (options->double_precision || options->csv || options->energy)) {
      status = fail("solwave run", "--precision, --format and --energy need --engine core");
      return;
    }
    status = run_command(*options);
  });
}

}  // namespace solwave::cli
