// What the robustness tests need beyond tests/support (whose run_engine
// runs a deck in-process): a program run that keeps its standard error and
// the signal that killed it, and the decks and messages the tests compare.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fortran_io/dialect.hpp"
#include "support/engines.hpp"

namespace solwave::test {

struct ProgramOutcome {
  std::string out, err;
  int status = 0;  // the exit status, or 128 + the signal that killed it
};

// PROGRAM ARGS... with standard input from the bytes of input (a file, so
// the program may seek), standard output and error kept apart; env holds
// "NAME=value" entries added to the environment.
ProgramOutcome run_with_input(const std::vector<std::string>& argv, std::string_view input,
                              const std::vector<std::string>& env = {});

// The path of a reference build (e.g. "gfortran"), or "" when absent.
std::string reference_program(const std::string& name);

// The cards of a deck, each without its '\n'.
std::vector<std::string> cards_of(const std::string& deck);
std::string deck_of(const std::vector<std::string>& cards, std::size_t count);

// The READ statement of legacy/solwave.f that gfortran's "At line L of file"
// names: "1003", "1001 N", "1002", "1001 IV", "1004", or "" when the message
// names none.
std::string gfortran_read_at(const std::string& gfortran_stderr);
// The READ a DeckError message of solwave names, in the same words.
std::string solwave_read_in(const std::string& message);

}  // namespace solwave::test
