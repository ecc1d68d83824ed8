// `solwave analyze`: a deck or a printout in, the solitary waves of every
// printed timestep out: where, how high, how wide, how fast; the energy;
// when they merge and separate.
#include <CLI/CLI.hpp>

#include <memory>
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/figures.hpp"
#include "analysis/plot_request.hpp"
#include "analysis/report.hpp"
#include "analysis/series.hpp"
#include "analysis/timeline.hpp"
#include "cli/analysis_input.hpp"
#include "cli/card_media_options.hpp"
#include "cli/choice.hpp"
#include "cli/command_options.hpp"
#include "cli/commands.hpp"

namespace solwave::cli {

using command_io::diagnose;
using command_io::OutputFile;

namespace {

struct AnalyzeOptions {
  std::string input = "-";
  std::string output = "-";
  bool csv = false;
  std::optional<int> figure, run;
  std::string timesteps;
  std::optional<double> dx, dt;
};

// Whether the run is one the request asks for, as the input streams by;
// with --figure and no --run, every run with the figure's parameters (and
// the first runs, for an input that is the figure's deck alone).
class RunChoice {
 public:
  RunChoice(const AnalyzeOptions& options, const analysis::Figure* figure)
      : options_(options), figure_(figure) {}
  bool operator()(const analysis::RunHeader& run) {
    const bool role0 = figure_ && analysis::figure_matches(*figure_, run, 0);
    const bool role1 = figure_ && previous_role0_ && analysis::figure_matches(*figure_, run, 1);
    previous_role0_ = role0;
    if (role0) matches.push_back(run.number);
    if (role1) seconds.push_back(run.number);
    const int count = figure_ ? figure_->runs : 1;
    if (options_.run) return run.number >= *options_.run && run.number < *options_.run + count;
    if (figure_) return run.number <= count || role0 || role1;
    return true;
  }
  std::vector<int> matches, seconds;

 private:
  const AnalyzeOptions& options_;
  const analysis::Figure* figure_;
  bool previous_role0_ = false;
};

std::string run_list(const std::vector<int>& runs) {
  std::string text;
  for (std::size_t i = 0; i < runs.size(); ++i)
    text += (i == 0 ? "" : i + 1 == runs.size() ? " and " : ", ") + std::to_string(runs[i]);
  return text;
}

int analyze_command(const AnalyzeOptions& options) {
  const std::string shown = command_io::input_name(options.input);
  const analysis::Figure* figure =
      options.figure ? analysis::find_figure(*options.figure) : nullptr;
  std::vector<int> timesteps;
  try {
    if (figure) timesteps = figure->timesteps;
    else if (!options.timesteps.empty()) timesteps = analysis::parse_timesteps(options.timesteps);
  } catch (const analysis::PlotError& error) {
    diagnose("{}: error: {}", shown, error.what());
    return 2;
  }
  RunChoice choice(options, figure);
  analysis::WaveAnalyzer analyzer(
      timesteps, [&](const analysis::RunHeader& run) { return choice(run); },
      [&](const std::string& text) { diagnose("{}: warning: {}", shown, text); });
  analysis::FeedOptions feed;
  feed.dx = options.dx;
  feed.dt = options.dt;
  std::optional<OutputFile> out;
  if (!open_output(out, options.output, options.input, "the table")) return 2;
  return stream_input(options.input, feed, analyzer, [&](const std::string&, auto&& warn) {
    const int count = analyzer.runs_seen;
    const int wanted = figure ? figure->runs : 1;
    auto has_all = [&](const analysis::RunAnalysis& a) {
      for (int k : timesteps)
        if (std::none_of(a.steps.begin(), a.steps.end(),
                         [&](const analysis::Step& s) { return s.timestep == k; }))
          return false;
      return true;
    };
    auto find = [&](int number) -> const analysis::RunAnalysis* {
      for (const analysis::RunAnalysis& a : analyzer.runs)
        if (a.run.number == number) return &a;
      return nullptr;
    };
    int first = options.run.value_or(1);
    int last = options.run ? first + wanted - 1 : figure ? wanted : count;
    if (figure && !options.run) {
      std::vector<int> full;
      for (int r : choice.matches) {
        const analysis::RunAnalysis* one = find(r);
        const analysis::RunAnalysis* two = wanted > 1 ? find(r + 1) : nullptr;
        const bool second = wanted == 1 || (two &&
                                            std::find(choice.seconds.begin(), choice.seconds.end(),
                                                      r + 1) != choice.seconds.end() &&
                                            has_all(*two));
        if (one && has_all(*one) && second) full.push_back(r);
      }
      if (full.size() == 1) {
        first = full.front();
        last = first + wanted - 1;
      } else if (full.size() > 1) {
        throw analysis::PlotError(fmt::format(
            "runs {} of the input have figure {}'s parameters and print its timesteps: choose "
            "one with --run R",
            run_list(full), figure->number));
      } else if (count > wanted) {
        throw analysis::PlotError(fmt::format(
            "no run of the input's {} has figure {}'s parameters and prints its timesteps{}: "
            "choose one with --run R",
            count, figure->number,
            choice.matches.empty()
                ? ""
                : fmt::format(" (run{} {} ha{} its parameters)",
                              choice.matches.size() == 1 ? "" : "s", run_list(choice.matches),
                              choice.matches.size() == 1 ? "s" : "ve")));
      }
    }
    if (first < 1 || last > count)
      throw analysis::PlotError(fmt::format("the input has {} run{}, not run {}", count,
                                            count == 1 ? "" : "s", first > count ? first : last));
    std::vector<analysis::RunAnalysis> runs;
    for (int r = first; r <= last; ++r) {
      const analysis::RunAnalysis* a = find(r);
      if (!a) throw analysis::PlotError(fmt::format("run {} was not analysed", r));
      for (int k : timesteps)
        if (std::none_of(a->steps.begin(), a->steps.end(),
                         [&](const analysis::Step& s) { return s.timestep == k; }))
          throw analysis::PlotError(
              a->cut_timestep && *a->cut_timestep == k
                  ? fmt::format("run {}'s timestep {} is cut: the printout ends inside its table",
                                r, k)
                  : fmt::format("run {} did not print timestep {}", r, k));
      runs.push_back(*a);
    }
    if (figure) {
      std::vector<const analysis::RunHeader*> headers;
      for (const analysis::RunAnalysis& a : runs) headers.push_back(&a.run);
      for (const std::string& warning : analysis::figure_mismatches(*figure, headers))
        warn(warning);
    }
    for (const analysis::RunAnalysis& a : runs)
      for (const std::string& warning : analysis::precision_warnings(a)) warn(warning);
    return write_output(*out,
                        options.csv ? analysis::csv_report(runs) : analysis::text_report(runs));
  });
}

}  // namespace

void add_analyze_command(CLI::App& app, int& status) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* analyze = app.add_subcommand(
      "analyze", "find the solitary waves of a deck's or a printout's timesteps and measure them");
  add_deck_or_printout_io(*analyze, options->input, options->output, "the table", "FILE");
  add_choice<bool>(*analyze, "--format", options->csv, {{"text", false}, {"csv", true}},
                   "a table for people (text, default) or for tools (csv)");
  CLI::Option* figure =
      add_figure_option(*analyze, options->figure,
                        "only the timesteps (and runs) figure N of the report shows");
  add_timesteps_option(*analyze, options->timesteps,
                       "only these printed timesteps, e.g. 15,100,200 (default: all)")
      ->excludes(figure);
  add_run_option(*analyze, options->run,
                 "only this run, from 1 (default: every run; with --figure, the run whose "
                 "parameters are the figure's)");
  add_printout_step_options(*analyze, options->dx, options->dt);
  add_card_media_options(*analyze);
  analyze->callback([options, &status] { status = analyze_command(*options); });
}

}  // namespace solwave::cli
