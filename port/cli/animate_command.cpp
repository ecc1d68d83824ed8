// `solwave animate`: a deck or a printout in, its printed timesteps out as a
// self-contained HTML page that plays them as a moving string.
#include <CLI/CLI.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/animation.hpp"
#include "analysis/figure_output.hpp"
#include "analysis/figures.hpp"
#include "analysis/plot_request.hpp"
#include "analysis/series.hpp"
#include "cli/analysis_input.hpp"
#include "cli/command_options.hpp"
#include "cli/commands.hpp"
#include "command_io/diagnostics.hpp"
#include "cli/option_checks.hpp"
#include "fortran_io/deck_error.hpp"
#include "printout/printout_reader.hpp"

namespace solwave::cli {

using command_io::diagnose;
using command_io::OutputFile;

namespace {

struct AnimateOptions {
  std::string input = "-";
  std::string output = "-";
  std::optional<int> run;
  bool overlay = false;
  std::string timesteps, particles;
  int fps = 10;
};

constexpr analysis::AnimationStroke kStrokes[] = {analysis::AnimationStroke::solid,
                                                  analysis::AnimationStroke::dotted,
                                                  analysis::AnimationStroke::dashed,
                                                  analysis::AnimationStroke::dash_dot};

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The report's figure whose deck this is: by the deck's file name, or else
// by its first run's EPS and DT and its printing every timestep the figure
// shows. Figures 1 and 2, 6 and 7 share all of these: then both are named.
std::vector<const analysis::Figure*> matching_figures(const std::string& name,
                                                      const analysis::Series& series) {
  std::vector<const analysis::Figure*> found;
  for (const analysis::Figure& figure : analysis::figures())
    if (base_name(name) == figure.deck) return {&figure};
  if (series.kind != analysis::InputKind::deck || series.runs.empty()) return found;
  const analysis::RunSeries& run = series.runs.front();
  for (const analysis::Figure& figure : analysis::figures()) {
    bool fits = static_cast<int>(series.runs.size()) >= figure.runs &&
                std::fabs(run.eps - figure.eps.front()) < 1e-6 &&
                std::fabs(run.timestep - figure.timestep) < 1e-9;
    for (int k : figure.timesteps) fits = fits && run.find(k) != nullptr;
    if (fits) found.push_back(&figure);
  }
  return found;
}

analysis::Animation make_animation(const analysis::Series& series, const AnimateOptions& options,
                                   const std::string& name) {
  const int count = static_cast<int>(series.runs.size());
  if (count == 0) throw analysis::PlotError("the input has no run");
  int first = options.run.value_or(1), last = options.overlay ? count : first;
  if (first > count)
    throw analysis::PlotError(
        fmt::format("the input has {} run{}, not run {}", count, count == 1 ? "" : "s", first));
  if (last - first + 1 > static_cast<int>(std::size(kStrokes)))
    throw analysis::PlotError(
        fmt::format("the input has {} runs; an overlay tells at most {} apart "
                    "(choose one with --run)",
                    count, std::size(kStrokes)));
  const analysis::RunSeries& lead = series.runs[static_cast<std::size_t>(first - 1)];

  std::vector<int> timesteps;
  if (options.timesteps.empty()) {
    // A cut printout's last table is not whole: it is never played.
    for (const analysis::Snapshot& snapshot : lead.snapshots)
      if (snapshot.complete) timesteps.push_back(snapshot.timestep);
  } else {
    timesteps = analysis::parse_timesteps(options.timesteps);
    for (int k : timesteps)
      if (const analysis::Snapshot* snapshot = lead.find(k); !snapshot || !snapshot->complete)
        throw analysis::PlotError(
            snapshot
                ? fmt::format("run {}'s timestep {} is cut: the printout ends inside its table",
                              first, k)
                : fmt::format("run {} did not print timestep {}", first, k));
  }

  analysis::Animation animation;
  animation.title = base_name(name);
  animation.fps = options.fps;
  for (int k : timesteps) animation.frames.push_back({k, k * lead.timestep});

  for (int r = first; r <= last; ++r) {
    const analysis::RunSeries& run = series.runs[static_cast<std::size_t>(r - 1)];
    int a = 0, b = run.particles - 1;
    if (!options.particles.empty()) std::tie(a, b) = analysis::parse_particles(options.particles);
    if (a < 0 || b >= run.particles || a > b)
      throw analysis::PlotError(fmt::format("run {} has particles P0 to P{}, not P{} to P{}", r,
                                            run.particles - 1, a, b));
    analysis::AnimationRun out;
    out.stroke = kStrokes[r - first];
    out.label = fmt::format("run {}: EPS = {}", r, analysis::short_number(run.eps));
    for (int i = a; i <= b; ++i) out.x.push_back(i * run.segment);
    for (int k : timesteps) {
      const analysis::Snapshot* snapshot = run.find(k);
      std::vector<double> y(out.x.size(), std::nan(""));
      if (snapshot)
        for (int i = a; i <= b && static_cast<std::size_t>(i) < snapshot->y.size(); ++i)
          y[static_cast<std::size_t>(i - a)] = snapshot->y[static_cast<std::size_t>(i)];
      out.frames.push_back(std::move(y));
    }
    animation.runs.push_back(std::move(out));
    animation.notes.push_back(
        fmt::format("run {}: N = {}, DX = {}, DT = {}, EPS = {}, MASS = {}", r, run.particles,
                    analysis::short_number(run.segment), analysis::short_number(run.timestep),
                    analysis::short_number(run.eps), analysis::short_number(run.mass)));
  }
  if (last > first)
    animation.notes.push_back(fmt::format("t is timestep times run {}'s DT", first));

  const std::vector<const analysis::Figure*> figures = matching_figures(name, series);
  if (!figures.empty()) {
    animation.marked_timesteps = figures.front()->timesteps;
    animation.marks_label = fmt::format("Figure {}", figures.front()->number);
    for (std::size_t f = 1; f < figures.size(); ++f)
      animation.marks_label +=
          fmt::format("{} {}", f + 1 == figures.size() ? " or" : ",", figures[f]->number);
    animation.notes.push_back("marked under the slider: the timesteps " + animation.marks_label +
                              " of the report shows");
  }
  return animation;
}

int animate_command(const AnimateOptions& options) {
  const std::string name = options.input == "-" ? "<stdin>" : options.input;
  std::optional<OutputFile> out;
  if (!open_output(out, options.output, options.input, "the page", command_io::Records::document))
    return 2;
  // The page holds every frame it plays, so the input is kept whole: as
  // much memory as the page's frames take.
  analysis::SeriesCollector collector;
  return stream_input(options.input, analysis::FeedOptions{}, collector,
                      [&](const std::string& shown, auto&&) {
                        analysis::Series& series = collector.series;
                        if (!series.runs.empty() &&
                            series.runs.front().provenance == analysis::Provenance::deck)
                          series.kind = analysis::InputKind::deck;
                        std::string page;
                        try {
                          page = analysis::render_html(make_animation(series, options, name));
                        } catch (const analysis::AnimationError& error) {
                          diagnose("{}: error: {}", shown, error.what());
                          return 2;
                        }
                        return write_output(*out, page);
                      });
}

}  // namespace

void add_animate_command(CLI::App& app, int& status) {
  auto options = std::make_shared<AnimateOptions>();
  CLI::App* animate = app.add_subcommand(
      "animate", "play a deck's or a printout's timesteps as a moving string (one HTML file)");
  add_deck_or_printout_io(*animate, options->input, options->output, "the page", "FILE.html");
  CLI::Option* run = add_run_option(*animate, options->run, "the run to play, from 1 (default 1)");
  animate
      ->add_flag("--overlay", options->overlay,
                 "play every run over the others: solid, dotted, dashed, dash-dot")
      ->excludes(run);
  add_timesteps_option(*animate, options->timesteps,
                       "only these printed timesteps, e.g. 200,205,210 (default: all)");
  animate
      ->add_option("--particles", options->particles,
                   "only the particles P_A to P_B (default: all)")
      ->option_text("A:B");
  animate->add_option("--fps", options->fps, "frames a second at speed 1x (default 10)")
      ->check(whole_number(1, 240, "a frame rate"))
      ->option_text("N");
  add_card_media_options(*animate);
  animate->callback([options, &status] { status = animate_command(*options); });
}

}  // namespace solwave::cli
