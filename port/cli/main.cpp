// solwave: the 1972 discrete-solitary-wave program, and tools around it.
//
//   solwave run [options] [DECK]   run a card deck, print the printout
//   solwave                        the same as `solwave run`, deck on stdin

#include <CLI/CLI.hpp>

#include <algorithm>
#include <utility>
#include <string>
#include <vector>

#include "cli/run_command.hpp"

namespace {

using solwave::cli::Engine;
using solwave::cli::RunOptions;

// A choice among named values, shown in --help as "--engine core|literal".
template <typename T>
CLI::Option* add_choice(CLI::App& app, const std::string& name, T& target,
                        const std::vector<std::pair<std::string, T>>& choices,
                        const std::string& help) {
  std::string names;
  for (const auto& [key, value] : choices) names += (names.empty() ? "" : "|") + key;
  // The option parses the choice's underlying integer; the text is the name.
  auto to_value = [choices, names](std::string& input) -> std::string {
    for (const auto& [key, value] : choices) {
      if (key == input) {
        input = std::to_string(static_cast<int>(value));
        return {};
      }
    }
    return "'" + input + "' is not one of " + names;
  };
  return app.add_option(name, target, help)
      ->transform(CLI::Validator(to_value, "", ""))
      ->option_text(names);
}

void add_run_options(CLI::App& run, RunOptions& options) {
  using solwave::fio::BlankMode;
  using solwave::fio::Dialect;
  run.add_option("DECK", options.deck, "card deck to run; - or absent: standard input");
  run.add_option("-o,--output", options.output, "write the printout to FILE")
      ->option_text("FILE");
  add_choice<Engine>(run, "--engine", options.engine,
                     {{"core", Engine::core}, {"literal", Engine::literal}},
                     "core: the modern core (default); literal: the line-for-line translation");
  add_choice<Dialect>(run, "--dialect", options.dialect,
                      {{"gfortran", Dialect::gfortran}, {"f2c", Dialect::f2c}},
                      "whose runtime the printout imitates (default gfortran)");
  add_choice<BlankMode>(run, "--blank", options.blank,
                        {{"null", BlankMode::null}, {"zero", BlankMode::zero}},
                        "blanks in numeric fields: ignored (null, gfortran's default) or "
                        "zeros (zero, FORTRAN 66)");
  add_choice<bool>(run, "--precision", options.double_precision,
                   {{"single", false}, {"double", true}},
                   "core engine: REAL (single, default) or DOUBLE PRECISION");
  add_choice<bool>(run, "--format", options.csv, {{"printout", false}, {"csv", true}},
                   "core engine: the printout (default) or a CSV table "
                   "run,timestep,t,particle,x,y,v");
  run.add_flag("--energy", options.energy, "core engine: an energy line per printed timestep");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"solwave: S. T. Jones's 1972 FORTRAN program for D. Greenspan's "
               "\"Discrete Solitary Waves\", and tools for its card decks"};
  app.name("solwave");
  app.set_version_flag("--version", std::string("solwave ") + SOLWAVE_VERSION);
  app.require_subcommand(0, 1);

  RunOptions run_options;
  CLI::App* run = app.add_subcommand("run", "run a card deck and write its printout");
  add_run_options(*run, run_options);

  // `solwave` alone, or `solwave DECK`, is `solwave run ...`.
  std::vector<std::string> args(argv + 1, argv + argc);
  const bool explicit_command =
      !args.empty() && (args[0] == "run" || args[0] == "--help" || args[0] == "-h" ||
                        args[0] == "--version");
  if (!explicit_command) args.insert(args.begin(), "run");
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : 2;
  }
  if (run_options.engine == Engine::literal &&
      (run_options.double_precision || run_options.csv || run_options.energy)) {
    std::fprintf(stderr,
                 "solwave: error: --precision, --format and --energy need --engine core\n");
    return 2;
  }
  return solwave::cli::run_command(run_options);
}
