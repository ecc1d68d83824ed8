// `solwave check`. The deck is walked exactly as `solwave run` walks it
// (core::walk_deck over core::DeckCards), with a fio::ReadObserver on the
// card reader that sees every READ, card and field; nothing is simulated.
// What is reported, and why:
//   - a card: tabs, control characters and bytes that are not ASCII (a
//     card punch has none; a UTF-8 character takes two or more columns),
//     anything but blanks past column 80 (the FORMATs never read it):
//     tools/card_text_checks.hpp;
//   - a field: an F field with d > 0 punched without a decimal point
//     (X3.9-1978 13.5.9.1: the point is implied d digits from the right);
//     one that reads differently with blanks ignored and with blanks as
//     zeros; one ended early by a comma (gfortran's rule for a file, not
//     FORTRAN 66's);
//   - a value: the program's own limits (core::string_limits,
//     core::velocity_limits, IPRINT = 0), as run reports them, and what
//     makes its arithmetic fail: DX = 0 or MASS = 0 (division by zero),
//     KMAX < 1, IPRINT < 0; values no string has (section 2 takes m, T0,
//     dx and dt positive, g and alpha not negative, 0 <= eps <= 1), and a
//     field that reads NaN or an infinity, which the program runs all the
//     same;
//   - a run whose shortest wave grows, under the scheme (2.2)-(2.3), by
//     more than 10^4 within its KMAX steps (tools/stability.hpp), at the
//     tension its largest initial velocity makes;
//   - a second velocity card on a string of N != 101: READ 1004 fills
//     V(JV2..100) whatever N is, which is the right end only for N = 101;
//   - cards after the STOP, which nothing reads, and the first of them that
//     cannot be decoded (tools/unread_cards.hpp), as every command says it.
// The first error (a field that cannot be read, the end of the deck, or a
// value at which run stops) ends the check, as it ends a run.
#include "tools/deck_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <map>
#include <optional>
#include <vector>

#include "deck/deck_cards.hpp"
#include "deck/deck_walk.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/edit_input.hpp"
#include "program/facts.hpp"
#include "tools/card_text_checks.hpp"
#include "tools/deck_listing.hpp"
#include "tools/unread_cards.hpp"

namespace solwave::tools {

namespace {

using detail::Card;
using detail::Diagnostic;
using detail::Statement;

constexpr int kCardColumns = program::kCardColumns;
constexpr char kStillRuns[] = "; solwave run runs it all the same";
constexpr auto kDeck = fio::FieldSource::external_record;  // as ReadStatement reads a card

std::string show_value(fio::FieldRead::Type type, double value) {
  if (type == fio::FieldRead::integer) return fmt::format("{}", static_cast<long long>(value));
  if (type == fio::FieldRead::real) return fmt::format("{}", static_cast<float>(value));
  return fmt::format("{}", value);
}

// The field read under the other blank mode: nullopt when it is no number
// there. A short card is padded to 80 columns for BLANK='ZERO', so a field
// cut short by the end of the card is padded to its width.
std::optional<std::string> read_other_way(const fio::FieldRead& read, fio::BlankMode blank) {
  std::string text = read.where.text;
  if (!read.ended_by_comma && text.size() < static_cast<std::size_t>(read.edit.width))
    text.resize(static_cast<std::size_t>(read.edit.width), ' ');
  fio::InputConversionError error;
  if (read.edit.descriptor == 'I') {
    std::int64_t value = 0;
    if (!fio::convert_i(text, blank, value, error, kDeck)) return std::nullopt;
    return show_value(fio::FieldRead::integer, static_cast<double>(value));
  }
  if (read.type == fio::FieldRead::real) {
    float value = 0;
    if (!fio::convert_f(text, read.edit.digits, blank, value, error, kDeck)) return std::nullopt;
    return show_value(read.type, value);
  }
  double value = 0;
  if (!fio::convert_f(text, read.edit.digits, blank, value, error, kDeck)) return std::nullopt;
  return show_value(read.type, value);
}

class DeckCheck : public fio::ReadObserver, private core::DeckVisitor<float> {
 public:
  DeckCheck(fio::CardReader& reader, const CheckOptions& options)
      : reader_(reader), options_(options), cards_(reader) {
    reader_.set_observer(this);
  }
  ~DeckCheck() override { reader_.set_observer(nullptr); }

  void check() {
    try {
      core::walk_deck(cards_, *this);
    } catch (const fio::DeckError& error) {
      diagnose(error.card(), error.column(), error.message(), true);
      return;
    }
    reading_past_stop_ = true;
    for (const UnreadCardWarning& warning : read_unread_cards(reader_))
      diagnose(warning.card, warning.column, warning.message, false);
  }

  std::vector<Statement> statements;
  std::vector<Card> cards;
  std::vector<Diagnostic> diagnostics;

 private:
  // ReadObserver

  void statement(std::string_view label, std::string_view format) override {
    Statement s{std::string(label), std::string(format), ""};
    second_velocities_ = false;
    if (label == "1004") {
      // The walk reads V(2..JV) first, then V(JV2..100), after each IV card.
      second_velocities_ = velocity_reads_ == 1;
      s.list = velocity_reads_++ == 0
                   ? fmt::format("(V(I,2),I=2,JV) with JV = {}", ranges_.jv)
                   : fmt::format("(V(I,2),I=JV2,100) with JV2 = {}", ranges_.jv2);
    }
    statements.push_back(std::move(s));
  }

  void card(int number, const std::string& text) override {
    cards.push_back(Card{number, text, reading_past_stop_ ? -1 : int(statements.size()) - 1, {}});
    check_card_text(number, text, diagnostics);
  }

  void field(const fio::FieldRead& read) override {
    // Kept for the listing alone: a deck of many velocities (punch checks
    // every deck it makes) would hold them all.
    if (options_.listing)
      cards.at(static_cast<std::size_t>(read.where.card - 1)).fields.push_back(read);
    fields_[read.where.variable] = read.where;
    const fio::FieldLocation& at = read.where;
    const std::string columns =
        fmt::format("columns {}-{}", at.first_column, at.first_column + read.edit.width - 1);
    const std::string edit = read.edit.descriptor == 'I'
                                 ? fmt::format("I{}", read.edit.width)
                                 : fmt::format("F{}.{}", read.edit.width, read.edit.digits);
    const std::string value = show_value(read.type, read.value);
    if (read.ended_by_comma)
      warn(at, at.last_column + 1,
           fmt::format("a comma in column {} ends {} ({}) early, as gfortran reads a file; "
                       "FORTRAN 66 has no such rule: punch the whole field",
                       at.last_column + 1, at.variable, columns));
    if (read.edit.descriptor == 'F' && read.edit.digits > 0 &&
        at.text.find_first_of("123456789") != std::string::npos &&  // 0 reads 0 anyway
        at.text.find('.') == std::string::npos)
      warn(at, at.first_column,
           fmt::format("{} \"{}\" in {} has no decimal point: {} reads it as {}, its last {} "
                       "digits being decimals; punch the point where it belongs",
                       at.variable, fio::printable(at.text), columns, edit, value,
                       read.edit.digits));
    const fio::BlankMode other =
        options_.blank == fio::BlankMode::null ? fio::BlankMode::zero : fio::BlankMode::null;
    const std::optional<std::string> other_value = read_other_way(read, other);
    if (other_value != value) {
      const std::string there = other_value ? *other_value : std::string("cannot be read");
      const std::string& null_value = other == fio::BlankMode::null ? there : value;
      const std::string& zero_value = other == fio::BlankMode::zero ? there : value;
      warn(at, at.first_column,
           fmt::format("{} \"{}\" in {} reads {} with blanks ignored (--blank null, gfortran) "
                       "but {} with blanks as zeros (--blank zero, a FORTRAN 66 card reader); "
                       "punch it right-justified without inner blanks",
                       at.variable, fio::printable(at.text), columns, null_value, zero_value));
    }
    if (read.type != fio::FieldRead::integer && !std::isfinite(read.value))
      warn(at, at.first_column,
           fmt::format("{} \"{}\" in {} reads {}: no string has such a value, and every "
                       "position it reaches is NaN{}",
                       at.variable, fio::printable(at.text), columns, value, kStillRuns));
    if (second_velocities_) {
      const int i = ranges_.jv2 + second_read_++;  // V(I,2)
      if (read.value != 0) {
        if (!second_nonzero_) {
          second_nonzero_ = read.where;
          second_first_nonzero_ = i;
        }
        second_last_nonzero_ = i;
      }
    }
  }

  // DeckVisitor

  void constants(const core::ConstantsCard<float>& constants) override {
    constants_ = constants;
    if (constants.segment == 0)
      warn(fields_["DX"], 0,
           "DX = 0: the program divides by DX (RDX=R(I)/DX, DYDX=.../DX), so every position "
           "after timestep 0 is NaN");
    if (constants.mass == 0)
      warn(fields_["MASS"], 0,
           "MASS = 0: the program divides the acceleration by MASS, so every position after "
           "timestep 0 is NaN or infinite");
    // Section 2: particles of mass m > 0 a distance dx > 0 apart, a reference
    // tension T0 > 0 (a string in compression buckles), g >= 0 and alpha >= 0.
    const auto unphysical = [&](const char* name, double value, const char* what) {
      warn(fields_[name], 0,
           fmt::format("{} = {}: {}; no string has it, and the positions it gives mean "
                       "nothing{}",
                       name, show_value(fio::FieldRead::real, value), what, kStillRuns));
    };
    if (constants.mass < 0) unphysical("MASS", constants.mass, "a mass is positive");
    if (constants.segment < 0)
      unphysical("DX", constants.segment, "the particles are DX > 0 apart (x(i) = i*DX)");
    if (constants.reference_tension <= 0)
      unphysical("T0", constants.reference_tension,
                 "the reference tension is positive: a string without tension, or in "
                 "compression, has no wave, and its positions grow to NaN");
    if (constants.gravity < 0) unphysical("G", constants.gravity, "(2.1) takes g >= 0");
    if (constants.viscosity < 0)
      unphysical("ALPHA", constants.viscosity,
                 "(2.1) takes alpha >= 0: a negative damping feeds the motion, which grows "
                 "without bound");
  }

  void string(const core::StringCard& string) override {
    string_ = string;
    report(core::string_limits(string));
  }

  void timestep(const core::TimestepCard<float>& timestep) override {
    if (timestep.timesteps < 1)
      warn(fields_["KMAX"], 0,
           fmt::format("KMAX = {} is less than 1: IF(K.LT.KMAX) comes after the step, so the "
                       "run still takes one step",
                       timestep.timesteps));
    if (timestep.print_interval < 0)
      warn(timestep.print_interval_field, 0,
           fmt::format("IPRINT = {} is negative: MOD(K,IPRINT) is 0 every {} steps, as for "
                       "IPRINT = {}",
                       timestep.print_interval, -timestep.print_interval,
                       -timestep.print_interval));
    timestep_ = timestep;
    const auto unphysical = [&](const char* name, double value, const char* what) {
      warn(fields_[name], 0,
           fmt::format("{} = {}: {}; no run has it, and the positions it gives mean nothing{}",
                       name, show_value(fio::FieldRead::real, value), what, kStillRuns));
    };
    if (timestep.timestep <= 0)
      unphysical("DT", timestep.timestep, "the time step is positive (t(k) = k*DT)");
    if (string_.tension_formula != 2 && (timestep.eps < 0 || timestep.eps > 1))
      unphysical("EPS", timestep.eps, "(2.4) takes 0 <= eps <= 1");
  }

  void velocity_ranges(const core::StringCard&, const core::VelocityCard& ranges) override {
    ranges_ = ranges;
    velocity_reads_ = 0;
    second_read_ = 0;
    second_nonzero_.reset();
    report(core::velocity_limits(ranges));
  }

  void run(const core::ConstantsCard<float>&, const core::StringCard&,
           const core::TimestepCard<float>& timestep, const core::VelocityCard&,
           const std::vector<float>& velocity) override {
    if (timestep.print_interval == 0)  // where run_deck stops, after reading the velocities
      fail(timestep.print_interval_field, core::print_interval_zero_message());
    if (second_nonzero_ && string_.particles != core::kSecondVelocitiesLast + 1 &&
        string_.particles >= 2)
      warn_right_end();
    check_stability(timestep, velocity);
  }

  // READ 1004,(V(I,2),I=JV2,100): V(I) is the velocity of P(I-1), so the
  // second card gives P(JV2-1)..P(99), the right end only where N = 101.
  void warn_right_end() {
    const int n = string_.particles;
    const int first = second_first_nonzero_ - 1, last = second_last_nonzero_ - 1;  // particles
    const std::string values =
        first == last ? fmt::format("P{}", first) : fmt::format("P{}..P{}", first, last);
    const std::string where =
        first > n - 2  ? fmt::format("all past P{}, the fixed right end: they move nothing", n - 1)
        : last > n - 1 ? fmt::format("and those past P{}, the fixed right end, move nothing", n - 2)
        : last < n - 2
            ? fmt::format("short of the right end: P{}..P{} stay at rest", last + 1, n - 2)
            : fmt::format(
                  "next to the right end P{} (only because the values after "
                  "them, up to V(100), are zeros)",
                  n - 1);
    warn(*second_nonzero_, 0,
         fmt::format("the second velocity READ fills V(JV2..100), P{}..P99, whatever N is; on "
                     "this string of N = {} (P0..P{}) its nonzero velocities go to {}, {}: "
                     "for a wave at the right end give them on the first card, V(2..JV) with "
                     "JV = {} (punch --left with zeros before them)",
                     ranges_.jv2 - 1, n, n - 1, values, where, n - 1));
  }

  // The run's growth of its shortest wave (estimate_stability), from the
  // largest velocity of a particle that moves, P1..P(N-2).
  void check_stability(const core::TimestepCard<float>& timestep,
                       const std::vector<float>& velocity) {
    double largest = 0;
    for (int i = 2; i <= string_.particles - 1 && i < static_cast<int>(velocity.size()); ++i)
      if (std::isfinite(velocity[static_cast<std::size_t>(i)]))
        largest = std::max(largest, std::fabs(double(velocity[static_cast<std::size_t>(i)])));
    const std::optional<StabilityEstimate> estimate =
        estimate_stability(constants_.mass, constants_.segment, constants_.reference_tension,
                           string_.tension_formula, timestep.eps, timestep.timestep, largest);
    if (!estimate || static_cast<double>(std::max(timestep.timesteps, 1L)) < estimate->steps)
      return;
    const bool linear = estimate->slope == 0 || estimate->speed == estimate->wave_speed;
    const std::string speed =
        linear ? fmt::format("c = sqrt(T0*DX/MASS) = {:.4g}", estimate->wave_speed)
               : fmt::format(
                     "c = {:.4g} at the largest slope |dy/dx| = {:.3g} the velocities "
                     "give, against sqrt(T0*DX/MASS) = {:.4g} on the straight string",
                     estimate->speed, estimate->slope, estimate->wave_speed);
    const std::string growth =
        estimate->steps < 1 ? std::string("more than 10^4 in one step")
                            : fmt::format("10^4 in {:.0f} steps", std::ceil(estimate->steps));
    warn(fields_["DT"], 0,
         fmt::format("unstable: with c*DT/DX = {:.4g} ({}), the scheme (2.2)-(2.3) multiplies "
                     "the shortest wave by {:.6g} a step, {}, and KMAX = {}: the run is likely "
                     "to end in asterisks and NaN; make DT or KMAX smaller",
                     estimate->courant, speed, estimate->growth, growth, timestep.timesteps));
  }

  void report(const std::vector<core::ProgramLimit>& limits) {
    for (const core::ProgramLimit& limit : limits)
      if (limit.stops) fail(limit.field, limit.message);
    // run's words ("running it anyway") told as what run does: check runs nothing.
    for (const core::ProgramLimit& limit : limits) {
      std::string message = limit.message;
      const std::string anyway = "; running it anyway";
      if (message.size() >= anyway.size() &&
          message.compare(message.size() - anyway.size(), anyway.size(), anyway) == 0)
        message.replace(message.size() - anyway.size(), anyway.size(), kStillRuns);
      warn(limit.field, 0, message);
    }
  }

  [[noreturn]] void fail(const fio::FieldLocation& field, const std::string& message) {
    throw fio::DeckError(reader_.deck_name(), field.card, field.first_column, message);
  }

  // column 0: the field's first column.
  void warn(const fio::FieldLocation& field, int column, const std::string& message) {
    diagnose(field.card, column ? column : field.first_column, message, false);
  }

  void diagnose(int card, int column, const std::string& message, bool error) {
    diagnostics.push_back(Diagnostic{card, column, error, message});
  }

  fio::CardReader& reader_;
  const CheckOptions& options_;
  core::DeckCards<float> cards_;
  core::ConstantsCard<float> constants_{};
  core::StringCard string_{};
  core::TimestepCard<float> timestep_{};
  bool second_velocities_ = false;                    // in the second READ 1004
  std::optional<fio::FieldLocation> second_nonzero_;  // its first value that is not 0
  int second_read_ = 0, second_first_nonzero_ = 0, second_last_nonzero_ = 0;  // I of V(I,2)
  core::VelocityCard ranges_{};
  int velocity_reads_ = 0;
  bool reading_past_stop_ = false;
  std::map<std::string, fio::FieldLocation> fields_;  // the last field read into each name
};

}  // namespace

CheckResult check_deck(std::istream& deck, const std::string& name, const CheckOptions& options,
                       std::ostream& listing, std::ostream& diagnostics) {
  fio::CardReader reader(deck, name, options.blank);
  DeckCheck check(reader, options);
  check.check();
  std::stable_sort(check.diagnostics.begin(), check.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.card < b.card; });

  CheckResult result;
  result.cards = static_cast<int>(check.cards.size());
  for (const Diagnostic& d : check.diagnostics) {
    (d.error ? result.errors : result.warnings) += 1;
    diagnostics << fmt::format("{}:{}:{}: {}: {}\n", name, d.card, d.column,
                               d.error ? "error" : "warning", d.message);
  }
  if (options.listing)
    result.listing_visits =
        detail::write_listing(listing, name, options.blank, reader.card_images(), check.statements,
                              check.cards, check.diagnostics);
  return result;
}

}  // namespace solwave::tools
