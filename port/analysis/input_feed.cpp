#include "analysis/input_feed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <streambuf>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "deck/energy.hpp"
#include "core/observer.hpp"
#include "deck/run_deck.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/printer.hpp"
#include "printout/printout_stream.hpp"

namespace solwave::analysis {

std::optional<BadValue> first_bad_value(std::span<const double> y) {
  for (std::size_t i = 0; i < y.size(); ++i) {
    // F10.5 prints 9999.99999 and -999.99999 at most; beyond, asterisks,
    // so that a deck blows up at the timestep its printout does.
    if (std::isfinite(y[i]) && y[i] < 9999.999995 && y[i] > -999.999995) continue;
    if (std::isfinite(y[i]))
      return BadValue{static_cast<int>(i), fmt::format("{:g}, too large for F10.5 (the printout's "
                                                       "field of asterisks)",
                                                       y[i])};
    return BadValue{static_cast<int>(i), std::isnan(y[i]) ? "NaN"
                                         : y[i] > 0       ? "Infinity"
                                                          : "-Infinity"};
  }
  return std::nullopt;
}

InputKind detect_input(std::string_view first) {
  if (!first.empty() && first.back() == '\r') first.remove_suffix(1);
  if (first == "1" || first.starts_with(" TIMESTEP=") || first.starts_with("     N=") ||
      first.starts_with("\f") || first.starts_with("run,timestep,"))
    return InputKind::printout;
  return InputKind::deck;
}

namespace {

// The input again from its start, after its first line was read to tell a
// deck from a printout: that line, then the rest of the source.
class Replay : public std::streambuf {
 public:
  Replay(std::string prefix, std::streambuf& source) : prefix_(std::move(prefix)), source_(source) {
    setg(prefix_.data(), prefix_.data(), prefix_.data() + prefix_.size());
  }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    // What the source holds without another read beyond one, so that a slow
    // pipe gives each line as it comes.
    if (traits_type::eq_int_type(source_.sgetc(), traits_type::eof())) return traits_type::eof();
    const std::streamsize available = std::max<std::streamsize>(1, source_.in_avail());
    chunk_.resize(static_cast<std::size_t>(std::min<std::streamsize>(available, 65536)));
    const std::streamsize got =
        source_.sgetn(chunk_.data(), static_cast<std::streamsize>(chunk_.size()));
    if (got <= 0) return traits_type::eof();
    setg(chunk_.data(), chunk_.data(), chunk_.data() + got);
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::string prefix_;
  std::streambuf& source_;
  std::vector<char> chunk_;
};

// The deck's runs, as the core simulates them.
class DeckFeed : public core::Observer<float> {
 public:
  explicit DeckFeed(RunSink& sink) : sink_(sink) {}

  void begin_run(const core::RunSetup<float>& run) override {
    finish();
    header_ = RunHeader{};
    header_.number = run.number;
    header_.particles = run.particles;
    header_.tension_formula = run.tension_formula;
    header_.eps = run.eps;
    header_.timestep = run.timestep;
    header_.segment = run.string.segment;
    header_.mass = run.string.mass;
    header_.reference_tension = run.string.reference_tension;
    for (const auto& list : run.listed_velocities)
      for (float v : list) header_.velocities.push_back(v);
    header_.provenance = Provenance::deck;
    open_ = true;
    sink_.begin_run(header_);
  }

  void observe(const core::RunSetup<float>& run, const core::StringState<float>& state) override {
    y_.assign(state.position.begin(), state.position.end());
    Profile profile;
    profile.timestep = static_cast<int>(state.timestep);
    profile.y = y_;
    profile.energy = core::string_energy(run, state).total();
    profile.bad = first_bad_value(y_);
    sink_.profile(header_, profile);
  }

  void finish() {
    if (open_) sink_.end_run(header_);
    open_ = false;
  }

 private:
  RunSink& sink_;
  RunHeader header_;
  std::vector<double> y_;
  bool open_ = false;
};

void feed_deck(std::istream& in, const std::string& name, RunSink& sink,
               const FeedOptions& feed_options, std::ostream& core_warnings) {
  fio::CardReader cards(in, name, fio::BlankMode::null);
  fio::Printer printer(fio::Dialect::gfortran);  // holds nothing: no table is printed
  DeckFeed feed(sink);
  core::DeckOptions options;
  options.format = core::TableFormat::none;
  options.observer = &feed;
  core::run_deck(cards, printer, options, core_warnings);
  feed.finish();
  if (feed_options.after_stop) feed_options.after_stop(cards);
}

// A printout's header as a RunHeader; the values as printed, unless given.
RunHeader printout_header(const printout::PrintoutStream& stream, const FeedOptions& options) {
  const printout::Run& run = stream.run();
  RunHeader header;
  header.number = stream.run_number();
  header.particles = std::isfinite(run.n.value) ? static_cast<int>(run.n.value) : -1;
  header.tension_formula =
      std::isfinite(run.tension_formula.value) ? static_cast<int>(run.tension_formula.value) : 0;
  header.eps = run.eps.value;
  header.timestep = run.dt.value;
  header.segment = run.dx.value;
  header.mass = run.mass.value;
  header.reference_tension = run.t0.value;
  for (const printout::Value& v : run.velocities) header.velocities.push_back(v.value);
  const bool csv = stream.source() == printout::Source::csv;
  header.provenance = csv ? Provenance::csv : Provenance::printout;
  header.dx_exact = csv || options.dx.has_value();
  header.dt_exact = csv || options.dt.has_value();
  if (options.dx) header.segment = *options.dx;
  if (options.dt) header.timestep = *options.dt;
  header.line = run.line;
  return header;
}

std::string bad_kind(const printout::Value& value) {
  switch (value.kind) {
    case printout::Value::overflow: return "a field of asterisks";
    case printout::Value::nan: return "NaN";
    case printout::Value::infinity: return value.value > 0 ? "Infinity" : "-Infinity";
    case printout::Value::number:
    case printout::Value::absent: break;
  }
  return "";
}

void feed_printout(std::istream& in, const std::string& name, RunSink& sink,
                   const FeedOptions& options,
                   const std::function<void(const std::string&)>& warn) {
  printout::PrintoutStream stream(in, name);
  RunHeader header;
  bool open = false, begun = false;
  std::vector<double> y;
  auto begin = [&] {
    if (begun) return;
    begun = true;
    if (!header.dt_exact && header.timestep == 0)
      warn(
          fmt::format("run {}: DT is printed as {} (F7.5): t = k dt is 0 at every timestep and "
                      "no speed can be measured; give the deck's DT with --dt",
                      header.number, stream.run().dt.text));
    sink.begin_run(header);
  };
  for (;;) {
    const printout::PrintoutStream::Item item = stream.next();
    if (item == printout::PrintoutStream::Item::run) {
      if (open) {
        begin();
        sink.end_run(header);
      }
      header = printout_header(stream, options);
      open = true;
      begun = false;
      if (header.particles >= 0) begin();
    } else if (item == printout::PrintoutStream::Item::table) {
      const printout::Table& table = stream.table();
      if (header.particles < 0) header.particles = static_cast<int>(table.y.size());  // N > 999
      begin();
      y.clear();
      Profile profile;
      for (std::size_t i = 0; i < table.y.size(); ++i) {
        // A field a line printer took column 1 of (printout_stream.hpp) is
        // unknown, not blown up: a gap in the string, never a wave.
        const printout::Value::Kind kind = table.y[i].kind;
        y.push_back(kind == printout::Value::absent ? std::numeric_limits<double>::quiet_NaN()
                                                    : table.y[i].value);
        if (!profile.bad && kind != printout::Value::number && kind != printout::Value::absent)
          profile.bad = BadValue{static_cast<int>(i), bad_kind(table.y[i])};
      }
      profile.timestep = table.timestep;
      profile.energy = table.energy;  // a CSV table's energy column, if any
      profile.y = y;
      profile.complete = table.complete;
      profile.line = table.line;
      sink.profile(header, profile);
    } else {
      break;
    }
  }
  if (open) {
    begin();
    sink.end_run(header);
  }
}

}  // namespace

InputKind feed_input(std::istream& in, const std::string& name, RunSink& sink,
                     const FeedOptions& options, std::ostream& core_warnings,
                     const std::function<void(const std::string&)>& warn) {
  // The first line, at most a record and its line end long.
  std::streambuf& source = *in.rdbuf();
  std::string first;
  while (first.size() <= printout::kMaxRecordLength + 1) {
    const auto c = source.sbumpc();
    if (std::char_traits<char>::eq_int_type(c, std::char_traits<char>::eof())) break;
    first += std::char_traits<char>::to_char_type(c);
    if (first.back() == '\n') break;
  }
  const InputKind kind = detect_input(std::string_view(first).substr(0, first.find('\n')));
  Replay replay(std::move(first), source);
  std::istream again(&replay);
  again.exceptions(std::ios::badbit);
  if (kind == InputKind::deck) feed_deck(again, name, sink, options, core_warnings);
  else feed_printout(again, name, sink, options, warn);
  return kind;
}

}  // namespace solwave::analysis
