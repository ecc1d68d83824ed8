#include "cli/run_command.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>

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

}  // namespace solwave::cli
