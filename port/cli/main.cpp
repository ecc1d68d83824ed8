// solwave: the 1972 discrete-solitary-wave program, and tools around it.
//
//   solwave run [options] [DECK]   run a card deck, print the printout
//   solwave [DECK]                 the same as `solwave run [DECK]`
//   solwave help [COMMAND]         the help of solwave or of COMMAND

#include <CLI/CLI.hpp>
#include <fmt/ranges.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <new>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "cli/commands.hpp"
#include "command_io/diagnostics.hpp"
#include "quoting/printable.hpp"

namespace {

// The edit distance of two words (insertions, deletions, substitutions and
// swaps of neighbours), for "did you mean".
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// Writes the text to standard output; false if it could not be written.
bool print(const std::string& text) {
  return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() &&
         std::fflush(stdout) == 0;
}

// A word that names no command and no file, and has no '.' or '/' of a
// path: a mistyped command rather than a deck.
bool looks_like_a_command(const std::string& word) {
  if (word.empty() || word.find_first_of("./") != std::string::npos || word[0] == '-') return false;
  struct stat status {};
  return ::stat(word.c_str(), &status) != 0 && errno == ENOENT;
}

// CLI11's message of a bad command line, each argument it echoes quoted
// as every message quotes it (quoting/printable.hpp): CLI11 echoes them as
// they came, control characters and a 100 KB argument whole.
std::string quote_arguments(std::string message, std::vector<std::string> args) {
  std::sort(args.begin(), args.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& arg : args) {
    const std::string shown = solwave::quoting::printable(arg);
    if (arg.empty() || shown == arg) continue;
    for (std::size_t at = 0; (at = message.find(arg, at)) != std::string::npos; at += shown.size())
      message.replace(at, arg.size(), shown);
  }
  return message;
}

int run(int argc, char** argv) {
  CLI::App app{
      "solwave: S. T. Jones's 1972 FORTRAN program for D. Greenspan's "
      "\"Discrete Solitary Waves\", and tools for its card decks"};
  app.name("solwave");
  app.set_version_flag("--version", std::string("solwave ") + SOLWAVE_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "`solwave DECK` and `solwave` alone (standard input) are `solwave run`; `solwave help "
      "COMMAND` is `solwave COMMAND --help`.");

  int status = 0;
  solwave::cli::add_run_command(app, status);
  solwave::cli::add_check_command(app, status);
  solwave::cli::add_punch_command(app, status);
  solwave::cli::add_diff_command(app, status);
  solwave::cli::add_plot_command(app, status);
  solwave::cli::add_analyze_command(app, status);
  solwave::cli::add_cards_command(app, status);
  solwave::cli::add_animate_command(app, status);

  std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  auto is_command = [&names](const std::string& word) {
    return std::find(names.begin(), names.end(), word) != names.end();
  };

  // solwave help [COMMAND]
  if (!args.empty() && args[0] == "help") {
    if (args.size() == 1) return print(app.help()) ? 0 : 2;
    if (args.size() == 2 && is_command(args[1]))
      return print(app.get_subcommand(args[1])->help("solwave")) ? 0 : 2;
    solwave::command_io::diagnose(
        "error: 'help' takes one command, one of {} (see 'solwave --help')",
        fmt::join(names, ", "));
    return 2;
  }

  // `solwave` alone, or `solwave DECK`, is `solwave run ...`; a word that
  // can be neither a deck nor a command is named as a mistyped command.
  const bool names_command = !args.empty() && (args[0] == "--help" || args[0] == "-h" ||
                                               args[0] == "--version" || is_command(args[0]));
  if (!args.empty() && !names_command && looks_like_a_command(args[0])) {
    const std::string& word = args[0];
    std::string nearest;
    std::size_t best = 3;  // at most two edits away
    for (const std::string& name : names) {
      const std::size_t d = distance(word, name);
      if (d < best) best = d, nearest = name;
    }
    solwave::command_io::diagnose(
        "error: '{}' is not a solwave command, nor a deck{} (commands: {}; see 'solwave --help')",
        solwave::quoting::printable(word),
        nearest.empty() ? "" : "; did you mean '" + nearest + "'?", fmt::join(names, ", "));
    return 2;
  }
  if (args.empty() || !names_command) args.insert(args.begin(), "run");
  const std::string command = args[0].rfind('-', 0) == 0 ? "run" : args[0];
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed
  try {
    app.parse(args);
  } catch (const CLI::ParseError& error) {
    // --help and --version as CLI11 prints them, written as any output is;
    // a bad command line in the form of every other message of solwave's,
    // status 2 as for bad input.
    if (error.get_exit_code() == 0) {
      std::ostringstream out, err;
      app.exit(error, out, err);
      return print(out.str()) ? 0 : 2;
    }
    std::vector<std::string> given(argv + 1, argv + argc);
    for (const std::string& arg : std::vector<std::string>(given))
      if (const std::size_t equals = arg.find('='); equals != std::string::npos)
        given.push_back(arg.substr(equals + 1));  // --option=value: CLI11 echoes the value
    solwave::command_io::diagnose("error: {} (see 'solwave {} --help')",
                                  quote_arguments(error.what(), given),
                                  solwave::quoting::printable(command));
    return 2;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  int status = 2;
  // Out of memory in any command, wherever no command caught it: a message
  // and status 2, never std::terminate.
  try {
    status = run(argc, argv);
  } catch (const std::bad_alloc&) {
    solwave::command_io::diagnose_line("error: out of memory");
    status = 2;
  }
  return solwave::command_io::exit_status(status);
}
