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
#include "analysis/animation_builder.hpp"
#include "analysis/plot_request.hpp"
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
  int every = 1;
};

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int animate_command(const AnimateOptions& options) {
  const std::string name = options.input == "-" ? "<stdin>" : options.input;
  const std::string shown = options.input == "-" ? "<stdin>" : fio::printable(options.input);
  analysis::AnimationRequest request;
  request.run = options.run;
  request.overlay = options.overlay;
  request.fps = options.fps;
  request.every = options.every;
  request.title = base_name(name);
  try {
    if (!options.timesteps.empty())
      request.timesteps = analysis::parse_timesteps(options.timesteps);
    if (!options.particles.empty())
      request.particles = analysis::parse_particles(options.particles);
  } catch (const analysis::PlotError& error) {
    diagnose("{}: error: {}", shown, fio::printable(error.what()));
    return 2;
  }
  std::optional<OutputFile> out;
  if (!open_output(out, options.output, options.input, "the page", command_io::Records::document))
    return 2;
  // Only the frames the page holds are kept (animation_builder.hpp).
  analysis::AnimationBuilder builder(request, [&](const std::string& text) {
    diagnose("{}: warning: {}", shown, text);
  });
  return stream_input(options.input, analysis::FeedOptions{}, builder,
                      [&](const std::string& where, auto&&) {
                        std::string page;
                        try {
                          page = analysis::render_html(builder.finish());
                        } catch (const analysis::AnimationError& error) {
                          diagnose("{}: error: {}", where, error.what());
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
  animate
      ->add_option("--every", options->every,
                   "play every K-th printed timestep (default 1; more when the page would hold "
                   "more than 8,388,608 positions)")
      ->check(whole_number(1, 1000000000, "a stride of timesteps"))
      ->option_text("K");
  add_card_media_options(*animate);
  animate->callback([options, &status] { status = animate_command(*options); });
}

}  // namespace solwave::cli
