#include "analysis/plot_request.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

#include "analysis/figures.hpp"
#include "analysis/input_feed.hpp"
#include "analysis/timeline.hpp"
#include "quoting/printable.hpp"

namespace solwave::analysis {

std::string short_number(double value) {
  std::string text = fmt::format("{:.6g}", value);
  return text == "-0" ? "0" : text;
}

std::string parameter_text(const std::string& name, double value) {
  return std::isnan(value) ? name + " unknown" : name + " = " + short_number(value);
}

namespace {

int parse_int(std::string_view text, const std::string& what) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw PlotError(fmt::format("'{}' is not a {}", quoting::printable(text), what));
  return value;
}

// Section 3's names for its three choices of eps.
std::string motion(double eps) {
  if (eps == 0) return "linear, ";
  if (std::abs(eps - .02) < 1e-6) return "mildly nonlinear, ";
  if (std::abs(eps - .1) < 1e-6) return "nonlinear, ";
  return "";
}

std::string list_of(const std::vector<int>& runs) {
  std::string text;
  for (std::size_t i = 0; i < runs.size(); ++i)
    text += (i == 0 ? "" : i + 1 == runs.size() ? " and " : ", ") + std::to_string(runs[i]);
  return text;
}

std::string velocities_of(const std::vector<double>& v) {
  std::string text;
  for (double x : v) text += (text.empty() ? "" : " ") + short_number(x);
  return text.empty() ? "none" : text;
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
    throw PlotError(fmt::format("'{}' is not a particle range A:B", quoting::printable(range)));
  const std::string_view text = range;
  const int first = parse_int(text.substr(0, colon), "particle");
  const int last = parse_int(text.substr(colon + 1), "particle");
  if (first >= last)
    throw PlotError(fmt::format("'{}': A must be less than B", quoting::printable(range)));
  return {first, last};
}

bool figure_matches(const Figure& figure, const RunHeader& run, int role) {
  if (role >= figure.runs || role >= static_cast<int>(figure.eps.size())) return false;
  if (run.particles != 101) return false;
  if (!(std::abs(run.segment - .02) < 1e-6)) return false;
  if (!(std::abs(run.eps - figure.eps[role]) < 1e-6)) return false;
  if (!(std::abs(run.timestep - figure.timestep) < 1e-9)) return false;
  return run.velocities == figure.velocities;
}

std::vector<std::string> figure_mismatches(const Figure& figure,
                                           const std::vector<const RunHeader*>& runs) {
  std::vector<std::string> warnings;
  for (std::size_t j = 0; j < runs.size() && j < figure.eps.size(); ++j) {
    const RunHeader& run = *runs[j];
    const double eps = figure.eps[j];
    // The run's own figure, if it is one, to say which it is.
    std::string own;
    for (const Figure& other : figures())
      if (other.number != figure.number && figure_matches(other, run, 0))
        own = fmt::format(" (it is figure {}'s run)", other.number);
    if (std::abs(run.eps - eps) > 1e-6 || std::abs(run.timestep - figure.timestep) > 1e-9)
      warnings.push_back(
          fmt::format("figure {} is eps = {}, dt = {}; run {} of the input has eps = {}, dt = {}{}",
                      figure.number, short_number(eps), short_number(figure.timestep), run.number,
                      short_number(run.eps), short_number(run.timestep), own));
    else if (run.velocities != figure.velocities)
      warnings.push_back(fmt::format(
          "figure {}'s velocities are {}; run {} of the input has {}: it is not the figure's run{}",
          figure.number, velocities_of(figure.velocities), run.number,
          velocities_of(run.velocities), own));
  }
  return warnings;
}

PlotBuilder::PlotBuilder(const PlotRequest& request, std::function<void(const std::string&)> warn)
    : request_(request), warn_(std::move(warn)) {
  if (request.figure) {
    figure_ = find_figure(*request.figure);
    if (!figure_)
      throw PlotError(fmt::format("there is no figure {}: the report has 1 to 9", *request.figure));
  }
  // Each timestep once, in the order first listed.
  for (int k : figure_ ? figure_->timesteps : request.timesteps)
    if (std::find(listed_.begin(), listed_.end(), k) == listed_.end()) listed_.push_back(k);
  if (listed_.size() > kMaxPanels)
    throw PlotError(fmt::format("{} timesteps asked for: a plot holds at most {} panels",
                                listed_.size(), kMaxPanels));
}

bool PlotBuilder::keeps(const RunHeader& run, bool roles[2]) const {
  roles[0] = roles[1] = false;
  if (figure_) {
    roles[0] = figure_matches(*figure_, run, 0);
    roles[1] = previous_role0_ && figure_matches(*figure_, run, 1);
  }
  if (request_.run) {
    const int last = *request_.run + (figure_ ? figure_->runs : 1) - 1;
    return run.number >= *request_.run && run.number <= last;
  }
  if (figure_)  // the first runs, in case the input is the figure's deck alone
    return run.number <= figure_->runs || roles[0] || roles[1];
  if (!request_.overlay && run.particles < 2) {
    if (warn_)
      warn_(fmt::format("run {} has N = {}: no string to draw", run.number, run.particles));
    return false;
  }
  return true;
}

void PlotBuilder::begin_run(const RunHeader& run) {
  ++runs_seen_;
  bool roles[2];
  const bool keep = keeps(run, roles);
  if (roles[0]) matches_.push_back(run.number);
  previous_role0_ = roles[0];
  current_ = nullptr;
  if (!keep) return;
  // Past the bound, a run with the figure's parameters is only counted.
  if (figure_ && !request_.run && curves_ + listed_.size() > kMaxCurves) return;
  kept_.push_back(Kept{run, {}, {}, false, {roles[0], roles[1]}});
  current_ = &kept_.back();
}

bool PlotBuilder::wanted(int timestep) const {
  if (!listed_.empty()) return std::find(listed_.begin(), listed_.end(), timestep) != listed_.end();
  const bool overlay = request_.overlay || (figure_ && figure_->runs > 1);
  if (overlay && !kept_.empty() && current_ != &kept_.front()) {
    for (const auto& [k, curve] : kept_.front().curves)
      if (k == timestep) return true;
    return false;
  }
  return true;
}

Curve PlotBuilder::curve_of(const RunHeader& run, const Profile& profile) const {
  const int first = figure_ ? figure_->first_particle : request_.first_particle.value_or(0);
  const int asked =
      figure_ ? figure_->last_particle : request_.last_particle.value_or(run.particles - 1);
  const int n = static_cast<int>(profile.y.size());
  const int last = std::min(asked, n - 1);
  Curve c;
  if (first < 0 || last < first) return c;
  const long count = static_cast<long>(last) - first + 1;
  auto point = [&](int i) {
    c.x.push_back(static_cast<double>(i) * run.segment);
    c.y.push_back(profile.y[static_cast<std::size_t>(i)]);
  };
  if (count <= 2 * kPlotColumns) {
    for (int i = first; i <= last; ++i) point(i);
    return c;
  }
  // More particles than the figure can show: the lowest and the highest
  // point of each pixel column, in the string's order, and a break where a
  // column holds a value that is no number.
  c.sampled = true;
  int column = -1, low = -1, high = -1;
  bool broken = false;
  auto flush = [&] {
    if (low >= 0) {
      point(std::min(low, high));
      if (high != low) point(std::max(low, high));
    }
    if (broken) {
      c.x.push_back(c.x.empty() ? first * run.segment : c.x.back());
      c.y.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    low = high = -1;
    broken = false;
  };
  for (int i = first; i <= last; ++i) {
    const int col = static_cast<int>((static_cast<long>(i - first) * kPlotColumns) / count);
    if (col != column) {
      flush();
      column = col;
    }
    const double y = profile.y[static_cast<std::size_t>(i)];
    if (!std::isfinite(y)) {
      broken = true;
      continue;
    }
    if (low < 0 || y < profile.y[static_cast<std::size_t>(low)]) low = i;
    if (high < 0 || y > profile.y[static_cast<std::size_t>(high)]) high = i;
  }
  flush();
  return c;
}

void PlotBuilder::profile(const RunHeader& run, const Profile& profile) {
  if (!current_) return;
  Kept& kept = *current_;
  if (!profile.complete) {
    kept.cut.push_back(profile.timestep);
    if (warn_) warn_(cut_message(run, profile.timestep, profile.line, profile.y.size()));
    return;
  }
  if (profile.bad && !kept.blown) {
    kept.blown = true;
    if (warn_)
      warn_(
          fmt::format("run {} blows up at timestep {}: P{} is {}; its values that are no "
                      "number are not drawn",
                      run.number, profile.timestep, profile.bad->particle, profile.bad->what));
  }
  if (!wanted(profile.timestep)) return;
  for (const auto& [k, curve] : kept.curves)
    if (k == profile.timestep) return;  // printed twice: the first is drawn
  if (kept.curves.size() + 1 > kMaxPanels || curves_ + 1 > kMaxCurves)
    throw PlotError(fmt::format(
        "run {} prints more timesteps than a plot holds (at most {} panels, {} curves): choose "
        "some with --timesteps, or one run with --run",
        run.number, kMaxPanels, kMaxCurves));
  kept.curves.emplace_back(profile.timestep, curve_of(run, profile));
  ++curves_;
}

void PlotBuilder::end_run(const RunHeader&) { current_ = nullptr; }

std::vector<const PlotBuilder::Kept*> PlotBuilder::choose() {
  auto find = [&](int number) -> const Kept* {
    for (const Kept& k : kept_)
      if (k.run.number == number) return &k;
    return nullptr;
  };
  const int wanted_runs = figure_ ? figure_->runs : 1;
  std::vector<const Kept*> runs;
  auto need = [&](int first_run) {
    const int last_run = first_run + wanted_runs - 1;
    if (first_run < 1 || last_run > runs_seen_)
      throw PlotError(fmt::format("{} needs run{} {}{}, and the input has {} run{}",
                                  figure_ ? fmt::format("figure {}", figure_->number) : "the plot",
                                  first_run == last_run ? "" : "s", first_run,
                                  first_run == last_run ? "" : fmt::format(" to {}", last_run),
                                  runs_seen_, runs_seen_ == 1 ? "" : "s"));
    for (int r = first_run; r <= last_run; ++r) runs.push_back(find(r));
  };
  if (request_.run) {
    need(*request_.run);
  } else if (figure_) {
    // The runs with the figure's parameters that printed its timesteps.
    auto whole = [&](const Kept* k) {
      if (!k) return false;
      for (int t : figure_->timesteps)
        if (std::none_of(k->curves.begin(), k->curves.end(),
                         [&](const auto& c) { return c.first == t; }))
          return false;
      return true;
    };
    std::vector<int> full;
    for (int r : matches_) {
      const Kept* one = find(r);
      const Kept* two = figure_->runs > 1 ? find(r + 1) : nullptr;
      if (whole(one) && (figure_->runs == 1 || (two && two->role[1] && whole(two))))
        full.push_back(r);
    }
    const std::string what =
        fmt::format("figure {}'s parameters (N = 101, dx = 0.02, eps = {}, dt = {}, velocities {})",
                    figure_->number, short_number(figure_->eps[0]), short_number(figure_->timestep),
                    velocities_of(figure_->velocities));
    if (full.size() == 1) {
      need(full.front());
    } else if (full.size() > 1) {
      throw PlotError(
          fmt::format("runs {} of the input have {} and print its timesteps: choose "
                      "one with --run R",
                      list_of(full), what));
    } else if (runs_seen_ <= wanted_runs) {
      need(1);  // the input is one figure's runs: drawn, with what differs
    } else {
      throw PlotError(fmt::format(
          "no run of the input's {} has {} and prints its timesteps{}: choose one with --run R",
          runs_seen_, what,
          matches_.empty()
              ? ""
              : fmt::format(" (run{} {} ha{} its parameters)", matches_.size() == 1 ? "" : "s",
                            list_of(matches_), matches_.size() == 1 ? "s" : "ve")));
    }
  } else {
    if (runs_seen_ == 0) throw PlotError("the input has no run");
    for (const Kept& k : kept_) runs.push_back(&k);
    if (runs.empty()) throw PlotError("no run of the input has a string to draw");
  }
  return runs;
}

Plot PlotBuilder::finish() {
  if (runs_seen_ == 0) throw PlotError("the input has no run");
  const std::vector<const Kept*> runs = choose();
  for (const Kept* k : runs)
    if (!k) throw PlotError("a plot holds at most " + std::to_string(kMaxCurves) + " curves");
  const bool overlay = request_.overlay || (figure_ && figure_->runs > 1);
  if (overlay && runs.size() > kMaxOverlayRuns)
    throw PlotError(
        fmt::format("{} runs to overlay: an overlay tells at most {} apart; choose "
                    "fewer with --run, or drop --overlay",
                    runs.size(), kMaxOverlayRuns));

  auto timesteps_of = [&](const Kept& k) {
    std::vector<int> timesteps = listed_;
    if (timesteps.empty())
      for (const auto& [t, curve] : (overlay ? *runs.front() : k).curves) timesteps.push_back(t);
    return timesteps;
  };
  auto curve = [&](const Kept& k, int t) -> const Curve* {
    for (const auto& [s, c] : k.curves)
      if (s == t) return &c;
    return nullptr;
  };
  for (const Kept* k : runs)
    for (int t : timesteps_of(*k))
      if (!curve(*k, t))
        throw PlotError(std::find(k->cut.begin(), k->cut.end(), t) != k->cut.end()
                            ? fmt::format("run {}'s timestep {} is cut: the printout ends inside "
                                          "its table",
                                          k->run.number, t)
                            : fmt::format("run {} did not print timestep {}", k->run.number, t));

  const int first = figure_ ? figure_->first_particle : request_.first_particle.value_or(0);
  auto last_of = [&](const RunHeader& run) {
    return figure_ ? figure_->last_particle : request_.last_particle.value_or(run.particles - 1);
  };
  Plot plot;
  plot.style = request_.style;
  plot.x_min = std::numeric_limits<double>::infinity();
  plot.x_max = -plot.x_min;
  for (const Kept* k : runs) {
    const RunHeader& run = k->run;
    const int last = last_of(run);
    if (first < 0 || last > run.particles - 1 || first >= last)
      throw PlotError(fmt::format("particles P{} to P{} are not on run {}'s string of P0 to P{}",
                                  first, last, run.number, run.particles - 1));
    plot.x_min = std::min(plot.x_min, first * run.segment);
    plot.x_max = std::max(plot.x_max, last * run.segment);
  }
  if (!(plot.x_max > plot.x_min))
    throw PlotError(fmt::format("run {}'s DX is {}: x = i dx gives the string no length to draw",
                                runs.front()->run.number, short_number(runs.front()->run.segment)));
  if (figure_) {
    std::vector<const RunHeader*> headers;
    for (const Kept* k : runs) headers.push_back(&k->run);
    for (std::string& warning : figure_mismatches(*figure_, headers))
      if (warn_) warn_(warning);
  }
  // A printout's DX to F5.3: x = i dx of the last particle drawn may be off
  // by i times half a unit of its last digit.
  for (const Kept* k : runs) {
    const RunHeader& run = k->run;
    if (run.provenance != Provenance::printout || run.dx_exact) continue;
    const int i = last_of(run);
    const double error = i * printed_half_unit(kDxDecimals);
    const double pixel = (plot.x_max - plot.x_min) / kPlotColumns;
    if (error > pixel && warn_)
      warn_(
          fmt::format("run {}: DX = {:.3f} is as the header prints it (F5.3); if the deck's has "
                      "more digits, x of P{} may be off by up to {:.4f} ({:.0f} px): give the "
                      "deck's DX with --dx",
                      run.number, run.segment, i, error, error / pixel));
  }
  const int last = last_of(runs.front()->run);
  plot.title = figure_            ? fmt::format("Figure {}", figure_->number)
               : runs.size() == 1 ? fmt::format("run {}", runs.front()->run.number)
                                  : fmt::format("runs {} to {}", runs.front()->run.number,
                                                runs.back()->run.number);
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const RunHeader& run = runs[j]->run;
    plot.notes.push_back(fmt::format(
        "{}run {}: {}{}, {}, N = {}{}",
        overlay ? fmt::format("{}: ", run_look(static_cast<Stroke>(j), plot.style)) : "",
        run.number, motion(run.eps), parameter_text("eps", run.eps),
        parameter_text("dt", run.timestep), run.particles,
        run.provenance == Provenance::csv ? " (a CSV table carries N, DX and DT only)" : ""));
    if (overlay && runs.size() > 3)
      plot.legend.push_back({static_cast<Stroke>(j), fmt::format("run {}", run.number)});
  }
  const bool same_last =
      std::all_of(runs.begin(), runs.end(), [&](const Kept* k) { return last_of(k->run) == last; });
  // A printout's y are as FORMAT 2003 printed them; a deck's are the
  // program's REALs, a CSV table's their exact decimals.
  const bool printed = std::any_of(runs.begin(), runs.end(), [](const Kept* k) {
    return k->run.provenance == Provenance::printout;
  });
  plot.notes.push_back(fmt::format("particles P{} to {}, x = {} to {}; y {}", first,
                                   same_last ? fmt::format("P{}", last) : "the last",
                                   short_number(plot.x_min), short_number(plot.x_max),
                                   printed ? "as printed" : "exact, as the run computed it"));

  auto drawn = [&](const Kept& k, int t, Stroke stroke) {
    Curve c = *curve(k, t);
    c.stroke = stroke;
    return c;
  };
  if (overlay) {
    for (int t : timesteps_of(*runs.front())) {
      Panel panel{fmt::format("t{}", t), {}};
      for (std::size_t j = 0; j < runs.size(); ++j)
        panel.curves.push_back(drawn(*runs[j], t, static_cast<Stroke>(j)));
      plot.panels.push_back(std::move(panel));
    }
  } else {
    for (const Kept* k : runs)
      for (int t : timesteps_of(*k)) {
        Curve c = drawn(*k, t, Stroke::solid);
        std::string label =
            runs.size() == 1 ? fmt::format("t{}", t) : fmt::format("run {}, t{}", k->run.number, t);
        if (std::none_of(c.y.begin(), c.y.end(), [](double y) { return std::isfinite(y); }) &&
            !c.y.empty())
          label += ": no value is a number (the run has blown up)";
        plot.panels.push_back(Panel{label, {std::move(c)}});
      }
  }
  return plot;
}

Plot make_plot(const Series& series, const PlotRequest& request,
               std::vector<std::string>& warnings) {
  PlotBuilder builder(request, [&](const std::string& w) { warnings.push_back(w); });
  replay(series, builder);
  return builder.finish();
}

}  // namespace solwave::analysis
