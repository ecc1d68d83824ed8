#include "analysis/plot_request.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <cmath>
#include <string_view>

#include "analysis/figures.hpp"

namespace solwave::analysis {

std::string short_number(double value) {
  std::string text = fmt::format("{:.6g}", value);
  return text == "-0" ? "0" : text;
}

namespace {

int parse_int(std::string_view text, const std::string& what) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw PlotError(fmt::format("'{}' is not a {}", text, what));
  return value;
}

// Section 3's names for its three choices of eps.
std::string motion(double eps) {
  if (eps == 0) return "linear, ";
  if (std::abs(eps - .02) < 1e-6) return "mildly nonlinear, ";
  if (std::abs(eps - .1) < 1e-6) return "nonlinear, ";
  return "";
}

const char* stroke_word(std::size_t j) {
  static const char* const words[] = {"solid", "dotted", "dashed"};
  return words[j % 3];
}

}  // namespace

std::vector<int> parse_timesteps(const std::string& list) {
  std::vector<int> timesteps;
  std::string_view rest = list;
  while (true) {
    const std::size_t comma = rest.find(',');
    timesteps.push_back(parse_int(rest.substr(0, comma), "timestep"));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return timesteps;
}

std::pair<int, int> parse_particles(const std::string& range) {
  const std::size_t colon = range.find(':');
  if (colon == std::string::npos)
    throw PlotError(fmt::format("'{}' is not a particle range A:B", range));
  const std::string_view text = range;
  const int first = parse_int(text.substr(0, colon), "particle");
  const int last = parse_int(text.substr(colon + 1), "particle");
  if (first >= last) throw PlotError(fmt::format("'{}': A must be less than B", range));
  return {first, last};
}

std::vector<std::string> figure_mismatches(const Figure& figure,
                                           const std::vector<const RunSeries*>& runs) {
  std::vector<std::string> warnings;
  for (std::size_t j = 0; j < runs.size() && j < figure.eps.size(); ++j) {
    const RunSeries& run = *runs[j];
    const double eps = figure.eps[j];
    if (std::abs(run.eps - eps) > 1e-6 || std::abs(run.timestep - figure.timestep) > 1e-9)
      warnings.push_back(fmt::format(
          "figure {} is eps = {}, dt = {}; run {} of the input has eps = {}, dt = {}",
          figure.number, short_number(eps), short_number(figure.timestep), run.number,
          short_number(run.eps), short_number(run.timestep)));
  }
  return warnings;
}

Plot make_plot(const Series& series, const PlotRequest& request,
               std::vector<std::string>& warnings) {
  if (series.runs.empty()) throw PlotError("the input has no run");
  const Figure* figure = nullptr;
  if (request.figure) {
    figure = find_figure(*request.figure);
    if (!figure) throw PlotError(fmt::format("there is no figure {}: the report has 1 to 9",
                                             *request.figure));
  }

  // The runs drawn.
  std::vector<const RunSeries*> runs;
  const int count = static_cast<int>(series.runs.size());
  int first_run = request.run.value_or(1), last_run = request.run.value_or(count);
  if (figure) last_run = first_run + figure->runs - 1;
  if (first_run < 1 || last_run > count)
    throw PlotError(fmt::format("{} needs run{} {}{}, and the input has {} run{}",
                                figure ? fmt::format("figure {}", figure->number) : "the plot",
                                first_run == last_run ? "" : "s", first_run,
                                first_run == last_run ? "" : fmt::format(" to {}", last_run),
                                count, count == 1 ? "" : "s"));
  for (int r = first_run; r <= last_run; ++r) {
    const RunSeries& run = series.runs[r - 1];
    // Every run by default: one that is no string (N < 2) is passed over.
    if (!figure && !request.run && !request.overlay && run.particles < 2) {
      warnings.push_back(fmt::format("run {} has N = {}: no string to draw", r, run.particles));
      continue;
    }
    runs.push_back(&run);
  }
  if (runs.empty()) throw PlotError("no run of the input has a string to draw");

  if (figure)
    for (std::string& warning : figure_mismatches(*figure, runs)) warnings.push_back(warning);
  const bool overlay = request.overlay || (figure && figure->runs > 1);

  // The timesteps: the figure's, the list, or every one a run printed (in
  // an overlay, every one the first run printed).
  const std::vector<int> listed = figure ? figure->timesteps : request.timesteps;
  auto timesteps_of = [&](const RunSeries& run) {
    std::vector<int> timesteps = listed;
    if (timesteps.empty())
      for (const Snapshot& snapshot : (overlay ? *runs.front() : run).snapshots)
        timesteps.push_back(snapshot.timestep);
    return timesteps;
  };
  for (const RunSeries* run : runs)
    for (int k : timesteps_of(*run))
      if (!run->find(k))
        throw PlotError(fmt::format("run {} did not print timestep {}", run->number, k));

  // The particles: the same first one in every run; the last one of each,
  // unless asked for, is its own P_{N-1}.
  const int first = figure ? figure->first_particle : request.first_particle.value_or(0);
  auto last_of = [&](const RunSeries& run) {
    return figure ? figure->last_particle : request.last_particle.value_or(run.particles - 1);
  };
  Plot plot;
  plot.x_min = std::numeric_limits<double>::infinity();
  plot.x_max = -plot.x_min;
  for (const RunSeries* run : runs) {
    const int last = last_of(*run);
    if (first < 0 || last > run->particles - 1 || first >= last)
      throw PlotError(fmt::format("particles P{} to P{} are not on run {}'s string of P0 to P{}",
                                  first, last, run->number, run->particles - 1));
    plot.x_min = std::min(plot.x_min, first * run->segment);
    plot.x_max = std::max(plot.x_max, last * run->segment);
  }
  const int last = last_of(*runs.front());
  plot.title = figure ? fmt::format("Figure {}", figure->number)
               : runs.size() == 1 ? fmt::format("run {}", runs.front()->number)
                                  : fmt::format("runs {} to {}", first_run, last_run);
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const RunSeries& run = *runs[j];
    plot.notes.push_back(fmt::format("{}run {}: {}eps = {}, dt = {}, N = {}",
                                     overlay ? fmt::format("{}: ", stroke_word(j)) : "",
                                     run.number, motion(run.eps), short_number(run.eps),
                                     short_number(run.timestep), run.particles));
  }
  const bool same_last = std::all_of(runs.begin(), runs.end(),
                                     [&](const RunSeries* run) { return last_of(*run) == last; });
  plot.notes.push_back(fmt::format("particles P{} to {}, x = {} to {}; y as printed", first,
                                   same_last ? fmt::format("P{}", last) : "the last",
                                   short_number(plot.x_min), short_number(plot.x_max)));

  auto curve = [&](const RunSeries& run, int k, Stroke stroke) {
    const Snapshot& snapshot = *run.find(k);
    Curve c;
    c.stroke = stroke;
    for (int i = first; i <= last_of(run) && i < static_cast<int>(snapshot.y.size()); ++i) {
      c.x.push_back(i * run.segment);
      c.y.push_back(snapshot.y[static_cast<std::size_t>(i)]);
    }
    return c;
  };
  if (overlay) {
    for (int k : timesteps_of(*runs.front())) {
      Panel panel{fmt::format("t{}", k), {}};
      for (std::size_t j = 0; j < runs.size(); ++j)
        panel.curves.push_back(curve(*runs[j], k, static_cast<Stroke>(j % 3)));
      plot.panels.push_back(std::move(panel));
    }
  } else {
    for (const RunSeries* run : runs)
      for (int k : timesteps_of(*run))
        plot.panels.push_back(
            Panel{runs.size() == 1 ? fmt::format("t{}", k) : fmt::format("run {}, t{}", run->number, k),
                  {curve(*run, k, Stroke::solid)}});
  }
  return plot;
}

}  // namespace solwave::analysis
