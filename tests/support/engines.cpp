#include "support/engines.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/run_deck.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/printer.hpp"
#include "literal/solwave_literal.hpp"

namespace solwave::test {

RunResult run_engine(Engine engine, std::string_view deck, fio::Dialect dialect,
                     fio::BlankMode blank) {
  std::istringstream in{std::string(deck)};
  fio::CardReader cards(in, "deck", blank);
  fio::Printer printer(dialect);
  RunResult result;
  try {
    if (engine == Engine::literal) {
      literal::run(cards, printer);
    } else {
      std::ostringstream warnings;
      core::run_deck(cards, printer, core::DeckOptions{}, warnings);
    }
  } catch (const fio::DeckError& error) {
    result.error = error.what();
    result.status = 2;
  }
  result.printout = printer.text();
  return result;
}

RunResult run_program(const std::string& program, std::string_view deck) {
  char path[] = "/tmp/solwave-deck-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  {
    std::ofstream out(path, std::ios::binary);
    out << deck;
  }
  close(fd);
  const std::string command = program + " < " + path + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed: " + command);
  RunResult result;
  char buffer[65536];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.printout.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  unlink(path);
  return result;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* engine_name(Engine engine) { return engine == Engine::literal ? "literal" : "core"; }

}  // namespace solwave::test
