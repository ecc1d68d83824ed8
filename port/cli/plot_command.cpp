// `solwave plot`: a deck or a printout in, a figure of the report as SVG, PNG or
// PDF out.
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "analysis/figure_output.hpp"
#include "analysis/plot_request.hpp"
#include "analysis/series.hpp"
#include "analysis/svg_plot.hpp"
#include "cli/analysis_input.hpp"
#include "cli/card_media_options.hpp"
#include "cli/choice.hpp"
#include "cli/command_options.hpp"
#include "cli/commands.hpp"

namespace solwave::cli {

using command_io::diagnose;
using command_io::OutputFile;

namespace {

struct PlotOptions {
  std::string input = "-";
  std::string output = "-";
  std::optional<int> figure, run;
  std::string timesteps, particles;
  bool overlay = false;
  analysis::FigureStyle style = analysis::FigureStyle::boxed;
  std::optional<double> dx, dt;
  // --format, when given; else -o's extension chooses.
  analysis::FigureFormat format_choice = analysis::FigureFormat::svg;
  std::optional<analysis::FigureFormat> format;
};

int plot_command(const PlotOptions& options) {
  analysis::PlotRequest request;
  request.figure = options.figure;
  request.run = options.run;
  request.overlay = options.overlay;
  request.style = options.style;
  const std::string shown = command_io::input_name(options.input);
  std::optional<analysis::PlotBuilder> builder;
  try {
    if (!options.timesteps.empty())
      request.timesteps = analysis::parse_timesteps(options.timesteps);
    if (!options.particles.empty()) {
      const auto [first, last] = analysis::parse_particles(options.particles);
      request.first_particle = first;
      request.last_particle = last;
    }
    builder.emplace(request,
                    [&](const std::string& text) { diagnose("{}: warning: {}", shown, text); });
  } catch (const analysis::PlotError& error) {
    diagnose("{}: error: {}", shown, error.what());
    return 2;
  }
  // The figure's format: --format, else -o's extension, else SVG.
  const analysis::FigureFormat format = options.format.value_or(
      analysis::format_from_extension(options.output).value_or(analysis::FigureFormat::svg));
  std::optional<OutputFile> out;
  if (!open_output(out, options.output, options.input, "the figure", command_io::Records::document))
    return 2;
  analysis::FeedOptions feed;
  feed.dx = options.dx;
  feed.dt = options.dt;
  return stream_input(options.input, feed, *builder, [&](const std::string&, auto&&) {
    std::string bytes;
    try {
      bytes = analysis::render_figure(analysis::render_svg(builder->finish()), format);
    } catch (const analysis::FigureError& error) {
      throw analysis::PlotError(error.what());
    }
    return write_output(*out, bytes);
  });
}

}  // namespace

void add_plot_command(CLI::App& app, int& status) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* plot = app.add_subcommand(
      "plot",
      "draw a deck's or a printout's timesteps as the report draws its figures (SVG, PNG, PDF)");
  add_deck_or_printout_io(*plot, options->input, options->output, "the figure",
                          "FILE.svg|FILE.png|FILE.pdf",
                          "; its extension .svg, .png or .pdf chooses the format");
  CLI::Option* format = add_choice<analysis::FigureFormat>(
      *plot, "--format", options->format_choice,
      {{"svg", analysis::FigureFormat::svg},
       {"png", analysis::FigureFormat::png},
       {"pdf", analysis::FigureFormat::pdf}},
      "the figure as svg, png (through librsvg and cairo) or pdf (default: by -o's extension, "
      "else svg)");
  add_choice<analysis::FigureStyle>(
      *plot, "--style", options->style,
      {{"boxed", analysis::FigureStyle::boxed}, {"report", analysis::FigureStyle::report}},
      "boxed (default): each panel framed, the axis in grey; report: as the report's figures "
      "were drawn, black line drawings with lettered axes, no frames, the particles as dots and "
      "each run of an overlay its own mark");
  CLI::Option* figure = add_figure_option(*plot, options->figure,
                                          "draw what figure N of the report shows: its timesteps, "
                                          "its particles, and for 4 and 5 both runs over each "
                                          "other");
  add_timesteps_option(*plot, options->timesteps,
                       "the printed timesteps to draw, one panel each (default: all)")
      ->excludes(figure);
  plot->add_option("--particles", options->particles,
                   "the particles P_A to P_B to draw (default: all)")
      ->option_text("A:B")
      ->excludes(figure);
  add_run_option(*plot, options->run,
                 "the run to draw, from 1 (default: every run; with --figure, the run whose "
                 "parameters are the figure's)");
  add_card_media_options(*plot);
  plot->add_flag("--overlay", options->overlay,
                 "draw the runs over each other, one panel a timestep, each run its own dashes "
                 "(solid, dotted, dashed, dash and dots), with a legend beyond three")
      ->excludes(figure);
  add_printout_step_options(*plot, options->dx, options->dt);
  plot->callback([options, format, &status] {
    if (format->count() > 0) options->format = options->format_choice;
    status = plot_command(*options);
  });
}

}  // namespace solwave::cli
