// `solwave diff [--tol X] [--quiet] A B`: two printouts compared as tables
// (tools/printout_diff.hpp). Exit 0 the same, 1 they differ, 2 trouble.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "printout/printout_reader.hpp"
#include "tools/printout_diff.hpp"

namespace solwave::cli {

namespace {

struct DiffCommandOptions {
  std::string a, b;
  tools::DiffOptions diff;
  bool quiet = false;
};

// The printout in a file ("-": standard input), or nullopt after a message.
std::optional<printout::Printout> read(const std::string& path) {
  const std::string name = path == "-" ? "<stdin>" : path;
  std::ostringstream text;
  if (path == "-") {
    text << std::cin.rdbuf();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      fmt::print(stderr, "solwave: {}: error: cannot open the printout: {}\n", name,
                 std::strerror(errno));
      return std::nullopt;
    }
    text << in.rdbuf();
  }
  try {
    return printout::read_printout(text.str(), name);
  } catch (const printout::PrintoutError& error) {
    fmt::print(stderr, "solwave: {}\n", error.what());
    return std::nullopt;
  }
}

int diff_command(const DiffCommandOptions& options) {
  if (options.a == "-" && options.b == "-") {
    fmt::print(stderr, "solwave: diff: error: only one of the printouts can be standard input\n");
    return 2;
  }
  const std::optional<printout::Printout> a = read(options.a), b = read(options.b);
  if (!a || !b) return 2;
  std::ostringstream report;
  const bool same = tools::diff_printouts(*a, options.a, *b, options.b, options.diff, report);
  if (!options.quiet) std::cout << report.str() << std::flush;
  return same ? 0 : 1;
}

}  // namespace

void add_diff_command(CLI::App& app, int& status) {
  auto options = std::make_shared<DiffCommandOptions>();
  CLI::App* diff = app.add_subcommand(
      "diff", "compare two printouts as tables: runs, timesteps, particles, values");
  diff->add_option("A", options->a, "a printout (- for standard input)")->required();
  diff->add_option("B", options->b, "the printout to compare it with")->required();
  diff->add_option("--tol", options->diff.tolerance,
                   "absolute tolerance: numbers this close are the same (default 0)")
      ->option_text("X")
      ->check(CLI::NonNegativeNumber);
  diff->add_flag("-q,--quiet", options->quiet, "print nothing; only the exit status tells");
  diff->footer("Exit status: 0 the same (within --tol), 1 they differ, 2 trouble (a file that "
               "cannot be read or is not a printout).");
  diff->callback([options, &status] { status = diff_command(*options); });
}

}  // namespace solwave::cli
