// Running a command line through the shell, as a user types it: the tests
// of the solwave command (tests/cli, tests/tools, tests/analysis) judge
// what it writes and how it exits.
#pragma once

#include <string>

namespace solwave::test {

struct CommandOutcome {
  std::string out;  // standard output
  std::string err;  // standard error
  int status = 0;   // the exit status, or 128 + the signal that ended it
};

// Runs COMMAND_LINE with /bin/sh; standard error goes to a temporary file
// of its own, because ctest runs the tests in parallel processes.
CommandOutcome run_shell(const std::string& command_line);

}  // namespace solwave::test
