#include "cli/run_command.hpp"

#include <CLI/CLI.hpp>

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "cli/card_media_options.hpp"
#include "cli/choice.hpp"
#include "cli/commands.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "cli/option_checks.hpp"
#include "command_io/output_file.hpp"
#include "command_io/signals.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/carriage.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/printer.hpp"
#include "literal/solwave_literal.hpp"
#include "arith/arithmetic_model.hpp"
#include "deck/blowup_watch.hpp"
#include "deck/run_deck.hpp"
#include "core/observer.hpp"
#include "core/worker_pool.hpp"

namespace solwave::cli {

using command_io::catch_termination_signals;
using command_io::DeckInput;
using command_io::DeckOpenError;
using command_io::DeckReadError;
using command_io::DeckWaiter;
using command_io::diagnose;
using command_io::diagnostic_stream;
using command_io::die_of_termination_signal;
using command_io::OutputFile;
using command_io::OutputFileError;
using command_io::set_safe_to_die;
using command_io::termination_signal;
namespace {

// Exit status of an internal error: a bug, not bad input (sysexits.h's
// EX_SOFTWARE), so that scripts and the fuzzers can tell the two apart.
constexpr int kInternalError = 70;

// Messages that are not about a card still use "solwave: WHERE: error: ...".
int fail(const std::string& where, const std::string& message) {
  diagnose("{}: error: {}", where, message);
  return 2;
}

// A closed pipe (solwave run deck | head -1) ends the command quietly, as
// it ends cat or grep: killed by SIGPIPE, nothing on standard error, status
// 141 in the shell. The default action is restored in case the parent left
// SIGPIPE ignored or blocked, which would turn the closed pipe into an EPIPE
// write error and a message.
void die_quietly_on_closed_pipe() {
  std::signal(SIGPIPE, SIG_DFL);
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  sigprocmask(SIG_UNBLOCK, &pipe_signal, nullptr);
}

// A termination signal was caught: the run stops after the record in hand.
struct Interrupted {};

// Between the engine and the printer and the deck: a caught signal stops
// the run at a whole record, after the block of records the printer has
// just passed on or, asked by the engine, after the step in hand (so
// within milliseconds when the printer is given nothing for long); before
// the deck is read where the read may wait, the printout so far is written
// out (and the signal may then end the command at once).
class RunWatch : public DeckWaiter, public core::StopRequest {
 public:
  RunWatch(fio::Printer& printer, const OutputFile& output, bool may_die_at_once)
      : printer_(printer), output_(output), may_die_at_once_(may_die_at_once) {}

  // The printer's per-block callback.
  void after_block() {
    if (termination_signal()) throw Interrupted{};
    // A write that failed (a full disk) ends the run here, not at its end.
    if (output_.error())
      throw fio::OutputError(
          fmt::format("cannot write the printout: {}", std::strerror(output_.error())));
  }
  void before_read() override {
    printer_.flush();
    if (termination_signal()) throw Interrupted{};
    if (may_die_at_once_) set_safe_to_die(true);
  }
  void after_read() override { set_safe_to_die(false); }
  bool requested() const override { return termination_signal() != 0; }

 private:
  fio::Printer& printer_;
  const OutputFile& output_;
  bool may_die_at_once_;
};

void run_engine(const RunOptions& options, fio::CardReader& cards, fio::Printer& printer,
                const core::StopRequest& stop) {
  if (options.engine == Engine::literal) {
    // --arithmetic ieee-single, or a historical machine's REAL (ieee-double
    // is refused for this engine when the command line is parsed). The
    // blow-up watch is the core's (deck/blowup_watch.hpp), shown the same
    // states.
    if (options.arithmetic.empty() || options.arithmetic == "ieee-single") {
      core::BlowupWatch<float> blowups(cards.deck_name(), options.dialect, false,
                                       diagnostic_stream());
      literal::run(cards, printer, literal::RunHooks<float>{{&blowups}, &stop});
    } else {
      core::BlowupWatch<arith::HistoricalFloat> blowups(cards.deck_name(), options.dialect, false,
                                                        diagnostic_stream());
      literal::run(cards, printer, arith::parse_model(options.arithmetic),
                   literal::RunHooks<arith::HistoricalFloat>{{&blowups}, &stop});
    }
    return;
  }
  core::DeckOptions deck_options;
  deck_options.precision =
      options.double_precision ? core::Precision::double_precision : core::Precision::single;
  // --arithmetic: IEEE single or double, or a historical machine's REAL
  // (the spelling is checked when the command line is parsed).
  if (options.arithmetic == "ieee-double") {
    deck_options.precision = core::Precision::double_precision;
  } else if (!options.arithmetic.empty() && options.arithmetic != "ieee-single") {
    deck_options.precision = core::Precision::historical;
    deck_options.arithmetic = arith::parse_model(options.arithmetic);
  }
  deck_options.format = options.csv ? core::TableFormat::csv : core::TableFormat::printout;
  deck_options.energy = options.energy;
  deck_options.threads = options.threads;
  deck_options.stop = &stop;
  deck_options.blowup_warnings = true;
  deck_options.progress = options.progress == RunOptions::Progress::automatic
                              ? isatty(STDERR_FILENO) != 0
                              : options.progress == RunOptions::Progress::on;
  core::run_deck(cards, printer, deck_options, diagnostic_stream());
  diagnostic_stream().flush();
}

}  // namespace

int run_command(const RunOptions& options) {
  die_quietly_on_closed_pipe();

  std::optional<DeckInput> deck;
  try {
    deck.emplace(options.deck);
  } catch (const DeckOpenError& error) {
    // Card 0: no card was read.
    return fail(command_io::input_name(options.deck) + ":0:0", error.what());
  }

  // Refused here, before anything is written, when it is the deck itself.
  std::optional<OutputFile> output;
  try {
    output.emplace(options.output, std::vector<std::string>{options.deck}, "the printout");
  } catch (const OutputFileError& error) {
    return fail(error.where(), error.what());
  }
  const std::string& out_name = output->name();
  catch_termination_signals();

  fio::CardReader cards(card_media_stream(*deck), deck->name(), options.blank);
  // Set when the run stopped at a card: printed after the printout is out.
  std::string deck_message;
  bool interrupted = false;
  bool stopped = false;  // the program's STOP
  {
    // The filter and the printer write to the output: they end (this block)
    // before it is closed below, so that neither touches a closed FILE.
    fio::CarriageFilter carriage(output->file(), options.carriage_asa);
    // Written by a thread of its own where there is a second processor, so
    // that the next records are made while the kernel takes the last ones:
    // to a file, a pipe, a socket. Not to a device: there (/dev/null, a
    // terminal) writing costs the run little and the thread more than it
    // saves (docs/performance.md, "The writer thread").
    fio::Printer printer(options.dialect, carriage.file(),
                         !output->device() && core::WorkerPool::hardware_threads() > 1);
    // Under --carriage asa the last line's end waits for the next record, so
    // a signal while the deck is read still goes by the flag.
    RunWatch watch(printer, *output, !options.carriage_asa);
    printer.set_block_callback([&watch] { watch.after_block(); });
    deck->set_waiter(&watch);
    try {
      run_engine(options, cards, printer, watch);
      stopped = true;
    } catch (const Interrupted&) {
      interrupted = true;
    } catch (const core::RunStopped&) {
      interrupted = true;
    } catch (const fio::DeckError& error) {
      deck_message = explain_card_error(error);
    } catch (const DeckReadError& error) {
      deck_message =
          fmt::format("{}:{}:1: error: cannot read card {} of the deck: {}", deck->name(),
                      cards.cards_read() + 1, cards.cards_read() + 1, error.what());
    } catch (const fio::OutputError& error) {
      deck->set_waiter(nullptr);
      printer.set_block_callback(nullptr);
      return fail(out_name, error.what());
    } catch (const std::bad_alloc&) {
      deck_message = deck->name() + ":" + std::to_string(cards.cards_read()) +
                     ":1: error: out of memory running the deck";
    } catch (const std::exception& error) {
      deck->set_waiter(nullptr);
      printer.set_block_callback(nullptr);
      try {
        printer.flush();
      } catch (const fio::OutputError&) {
      }
      diagnose("{}:{}: internal error: {} (please report it, with the deck)", deck->name(),
               cards.cards_read(), error.what());
      return kInternalError;
    }
    deck->set_waiter(nullptr);
    printer.set_block_callback(nullptr);
    // Everything printed before the bad card is written out, then the message.
    try {
      printer.flush();
      carriage.finish();
    } catch (const fio::OutputError& error) {
      if (!deck_message.empty()) diagnose("{}", deck_message);
      fail(out_name, error.what());
      if (interrupted) die_of_termination_signal();
      return 2;
    }
  }
  try {
    output->close(stopped);
  } catch (const OutputFileError& error) {
    if (!deck_message.empty()) diagnose("{}", deck_message);
    fail(error.where(), error.what());
    if (interrupted) die_of_termination_signal();
    return 2;
  }
  if (interrupted) die_of_termination_signal();
  if (!deck_message.empty()) {
    diagnose("{}", deck_message);
    return 2;
  }
  if (deck->regular_file()) warn_of_cards_after_stop(cards);
  return 0;
}

void add_run_command(CLI::App& app, int& status) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "run a card deck and write its printout");
  run->add_option("DECK", options->deck, "card deck to run; - or absent: standard input");
  run->add_option("-o,--output", options->output,
                  "write the printout to FILE, replacing what it held (an existing FILE is "
                  "emptied only when the first record is ready; FILE may not be the deck)")
      ->option_text("FILE");
  add_choice<Engine>(*run, "--engine", options->engine,
                     {{"core", Engine::core}, {"literal", Engine::literal}},
                     "core: the modern core (default); literal: the line-for-line translation");
  add_choice<fio::Dialect>(*run, "--dialect", options->dialect,
                           {{"gfortran", fio::Dialect::gfortran}, {"f2c", fio::Dialect::f2c}},
                           "whose runtime the printout imitates (default gfortran)");
  add_choice<fio::BlankMode>(*run, "--blank", options->blank,
                             {{"null", fio::BlankMode::null}, {"zero", fio::BlankMode::zero}},
                             "blanks in numeric fields: ignored (null, gfortran's default) or "
                             "zeros (zero, FORTRAN 66)");
  add_choice<bool>(*run, "--precision", options->double_precision,
                   {{"single", false}, {"double", true}},
                   "core engine: REAL (single, default) or DOUBLE PRECISION");
  run->add_option(
         "--arithmetic", options->arithmetic,
         "ieee-single (default), ieee-double (= --precision double; core engine), "
         "or a 1972 machine's REAL: univac1108[:arith=chop|round|even,sqrt=chop|round|even,"
         "input=chop|round|divide,output=even|up] or ibm360[:...] (docs/arithmetic.md)")
      ->option_text("SPEC")
      ->check(CLI::Validator(
          [](std::string& spec) -> std::string {
            if (spec == "ieee-single" || spec == "ieee-double") return {};
            try {
              (void)arith::parse_model(spec);
            } catch (const arith::ModelSpecError& error) {
              return error.what();
            }
            return {};
          },
          "", ""));
  add_choice<bool>(*run, "--format", options->csv, {{"printout", false}, {"csv", true}},
                   "core engine: the printout (default) or a CSV table "
                   "run,timestep,t,particle,x,y,v");
  run->add_flag("--energy", options->energy, "core engine: an energy line per printed timestep");
  run->add_option("--threads", options->threads,
                  "core engine: step long strings on up to N threads, one per 16384 "
                  "particles, at most one per processor; the same numbers on any count "
                  "(default 1)")
      ->option_text("N")
      ->check(whole_number(1, 0, "a thread count"));
  run->add_flag_callback(
      "--progress", [options] { options->progress = RunOptions::Progress::on; },
      "core engine: a progress line on standard error for runs longer than a second "
      "(default: only when standard error is a terminal; the last of the two counts)");
  run->add_flag_callback(
      "--no-progress", [options] { options->progress = RunOptions::Progress::off; },
      "no progress line");
  add_choice<bool>(*run, "--carriage", options->carriage_asa, {{"none", false}, {"asa", true}},
                   "column 1: printed as data (none, default) or as a line printer's carriage "
                   "control, as asa(1) renders it (asa)");
  add_card_media_options(*run);
  run->footer(
      "Exit status: 0 after the program's STOP; 2 on bad input, an output that cannot be "
      "written or a lost message; 70 on an internal error; killed by SIGPIPE on a closed pipe; "
      "after SIGINT, SIGTERM or SIGHUP, the printout so far is written out and the signal ends "
      "solwave (130, 143, 129).");
  run->callback([options, &status] {
    if (options->engine == Engine::literal &&
        (options->double_precision || options->csv || options->energy || options->threads != 1)) {
      status = fail("run", "--precision, --format, --energy and --threads need --engine core");
      return;
    }
    if (options->csv && options->carriage_asa) {
      status = fail("run",
                    "--carriage asa reads column 1 of a printout as carriage control; a CSV "
                    "table has none: --format csv takes --carriage none");
      return;
    }
    const int processors = core::WorkerPool::hardware_threads();
    if (options->threads > processors) {
      diagnose("run: note: --threads {}: {} processor{} to run on; using {}", options->threads,
               processors, processors == 1 ? "" : "s", processors);
      options->threads = processors;
    }
    if (options->engine == Engine::literal && options->arithmetic == "ieee-double") {
      status = fail("run",
                    "--arithmetic " + fio::printable(options->arithmetic) + " needs --engine core");
      return;
    }
    if (options->double_precision && !options->arithmetic.empty() &&
        options->arithmetic != "ieee-double") {
      status = fail("run", "--precision double is --arithmetic ieee-double; the two disagree");
      return;
    }
    status = run_command(*options);
  });
}

}  // namespace solwave::cli
