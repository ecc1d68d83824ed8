#include "analysis/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "analysis/plot_request.hpp"

namespace solwave::analysis {

namespace {

std::string numbers(const std::vector<int>& list, const char* separator) {
  std::string text;
  for (int n : list) text += (text.empty() ? "" : separator) + std::to_string(n);
  return text;
}

const char* origin_name(Origin origin) {
  switch (origin) {
    case Origin::continues: return "continues";
    case Origin::merge: return "merge";
    case Origin::separation: return "separation";
    case Origin::found: break;
  }
  return "found";
}

std::string optional_number(const std::optional<double>& value, const char* spec) {
  return value ? fmt::format(fmt::runtime(spec), *value) : "n/a";
}

// A number in a CSV field as pandas and R read it: NaN, Inf, -Inf; an
// absent one as an empty field.
std::string csv_number(double value, const char* spec) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
  return fmt::format(fmt::runtime(spec), value);
}
std::string csv_number(const std::optional<double>& value, const char* spec) {
  return value ? csv_number(*value, spec) : "";
}

const char* kind_name(const Wave& wave) { return wave.sign < 0 ? "trough" : "crest"; }

std::string wave_at(const TrackedWave& w) {
  return fmt::format("{} {:.5f} at P{} (x = {:.3f})", kind_name(w.wave), w.wave.amplitude,
                     w.wave.particle, w.wave.x);
}

// The events of one step, as sentences.
std::vector<std::string> events(const Step& before, const Step& step) {
  std::vector<std::string> lines;
  const std::string at = fmt::format("t{}", step.timestep);
  const std::string prev = fmt::format("t{}", before.timestep);
  for (const TrackedWave& w : step.waves) {
    if (w.origin == Origin::merge)
      lines.push_back(fmt::format("{}: merge: waves {} of {} are one wave, {}: {}", at,
                                  numbers(w.from, " and "), prev, w.number, wave_at(w)));
    if (w.origin == Origin::found)
      lines.push_back(fmt::format("{}: found: wave {}, {}", at, w.number, wave_at(w)));
  }
  for (std::size_t j = 0; j < step.waves.size(); ++j) {
    const TrackedWave& w = step.waves[j];
    if (w.origin != Origin::separation ||
        (j > 0 && step.waves[j - 1].origin == Origin::separation &&
         step.waves[j - 1].from == w.from))
      continue;
    std::string parts;
    std::vector<int> into;
    for (std::size_t k = j; k < step.waves.size() && step.waves[k].origin == Origin::separation &&
                            step.waves[k].from == w.from;
         ++k) {
      into.push_back(step.waves[k].number);
      parts += fmt::format("{}{}", parts.empty() ? "" : "; ", wave_at(step.waves[k]));
    }
    lines.push_back(fmt::format("{}: separation: wave {} of {} is waves {}: {}", at, w.from.front(),
                                prev, numbers(into, " and "), parts));
  }
  for (int n : step.lost) lines.push_back(fmt::format("{}: lost: wave {} of {}", at, n, prev));
  return lines;
}

}  // namespace

std::string text_report(const std::vector<RunAnalysis>& runs) {
  std::string text;
  auto out = std::back_inserter(text);
  for (const RunAnalysis& analysis : runs) {
    const RunHeader& run = analysis.run;
    if (!text.empty()) text += '\n';
    fmt::format_to(out, "run {}: N = {}, {}, {}, {}{}\n", run.number, run.particles,
                   parameter_text("eps", run.eps), parameter_text("dt", run.timestep),
                   parameter_text("dx", run.segment),
                   run.provenance == Provenance::printout && !(run.dx_exact && run.dt_exact)
                       ? " (as printed)"
                   : run.provenance == Provenance::csv ? " (a CSV table carries N, DX and DT only)"
                                                       : "");
    if (analysis.blown)
      fmt::format_to(out, "blown up: {}\n",
                     blow_up_message(run, *analysis.blown_timestep, *analysis.blown));
    if (analysis.cut_timestep)
      fmt::format_to(out, "cut: the printout ends inside timestep {} (line {}), not measured\n",
                     *analysis.cut_timestep, analysis.cut_line);
    fmt::format_to(out,
                   "waves: crests and troughs of at least {:.5f} in |y| ({} of the run's largest "
                   "|y|, {:.5f} at t{}), two waves where the string between dips below half the "
                   "lower one; wells of at least {:.5f}\n\n",
                   analysis.criteria.threshold, kThresholdFraction, analysis.largest,
                   analysis.largest_timestep, analysis.criteria.well_depth);
    fmt::format_to(
        out, "{:>8} {:>8} {:>12} {:>4} {:>6} {:>8} {:>8} {:>9} {:>8} {:>8} {:>8} {:>14}  {}\n",
        "timestep", "t", "energy", "wave", "kind", "particle", "x", "amplitude", "width", "base",
        "speed", "well", "origin");
    for (const Step& step : analysis.steps) {
      const std::string head =
          fmt::format("{:>8} {:>8} {:>12}", step.timestep, short_number(step.time),
                      optional_number(step.energy, "{:.7g}"));
      if (step.blown) fmt::format_to(out, "{} {:>4}  blown up\n", head, "-");
      else if (step.waves.empty()) fmt::format_to(out, "{} {:>4}\n", head, "-");
      for (const TrackedWave& w : step.waves) {
        const std::string well =
            w.wave.well ? fmt::format("{:.5f} at P{}", w.wave.well->depth, w.wave.well->particle)
                        : "-";
        std::string origin = origin_name(w.origin);
        if (!w.from.empty()) origin += " " + numbers(w.from, "+");
        fmt::format_to(
            out, "{} {:>4} {:>6} {:>8} {:>8.5f} {:>9.5f} {:>8.5f} {:>8.5f} {:>8} {:>14}  {}\n",
            w.number == 1 ? head : std::string(head.size(), ' '), w.number, kind_name(w.wave),
            w.wave.particle, w.wave.x, w.wave.amplitude, w.wave.width, w.wave.base,
            optional_number(w.speed, "{:.3f}"), well, origin);
      }
    }
    std::vector<std::string> lines;
    for (std::size_t s = 1; s < analysis.steps.size(); ++s)
      for (std::string& line : events(analysis.steps[s - 1], analysis.steps[s]))
        lines.push_back(std::move(line));
    fmt::format_to(out, "\nevents:{}\n", lines.empty() ? " none" : "");
    for (const std::string& line : lines) fmt::format_to(out, "  {}\n", line);
  }
  return text;
}

std::string csv_report(const std::vector<RunAnalysis>& runs) {
  std::string text =
      "run,timestep,t,energy,wave,kind,particle,x,amplitude,width,base,speed,well_depth,"
      "well_particle,origin,from\n";
  auto out = std::back_inserter(text);
  for (const RunAnalysis& analysis : runs) {
    for (const Step& step : analysis.steps) {
      const std::string head =
          fmt::format("{},{},{},{}", analysis.run.number, step.timestep,
                      csv_number(step.time, "{:.6g}"), csv_number(step.energy, "{:.12g}"));
      if (step.blown) {
        fmt::format_to(out, "{},,,,,,,,,,,blown up,\n", head);
        continue;
      }
      if (step.waves.empty() && step.lost.empty()) fmt::format_to(out, "{},,,,,,,,,,,,\n", head);
      for (const TrackedWave& w : step.waves) {
        fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", head, w.number,
                       kind_name(w.wave), w.wave.particle, csv_number(w.wave.x, "{:.6f}"),
                       csv_number(w.wave.amplitude, "{:.5f}"), csv_number(w.wave.width, "{:.6f}"),
                       csv_number(w.wave.base, "{:.6f}"), csv_number(w.speed, "{:.6g}"),
                       w.wave.well ? fmt::format("{:.5f}", w.wave.well->depth) : "",
                       w.wave.well ? std::to_string(w.wave.well->particle) : "",
                       origin_name(w.origin), numbers(w.from, "+"));
      }
      for (int n : step.lost) fmt::format_to(out, "{},,,,,,,,,,,lost,{}\n", head, n);
    }
  }
  return text;
}

}  // namespace solwave::analysis
