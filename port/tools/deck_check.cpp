// `solwave check`. The deck is walked exactly as `solwave run` walks it
// (core::walk_deck over core::DeckCards), with a fio::ReadObserver on the
// card reader that sees every READ, card and field; nothing is simulated.
// What is reported, and why:
//   - a card: tabs, control characters and bytes that are not ASCII (a
//     card punch has none; a UTF-8 character takes two or more columns),
//     anything but blanks past column 80 (the FORMATs never read it);
//   - a field: an F field with d > 0 punched without a decimal point
//     (X3.9-1978 13.5.9.1: the point is implied d digits from the right);
//     one that reads differently with blanks ignored and with blanks as
//     zeros; one ended early by a comma (gfortran's rule for a file, not
//     FORTRAN 66's);
//   - a value: the program's own limits (core::string_limits,
//     core::velocity_limits, IPRINT = 0), as run reports them, and what
//     makes its arithmetic fail: DX = 0 or MASS = 0 (division by zero),
//     KMAX < 1, IPRINT < 0, a Courant number c*DT/DX >= 1;
//   - cards after the STOP, which nothing reads.
// The first error (a field that cannot be read, the end of the deck, or a
// value at which run stops) ends the check, as it ends a run.
#include "tools/deck_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <vector>

#include "core/deck_cards.hpp"
#include "core/deck_walk.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/edit_input.hpp"
#include "tools/deck_listing.hpp"

namespace solwave::tools {

namespace {

using detail::Card;
using detail::Diagnostic;
using detail::Statement;

constexpr int kCardColumns = 80;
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
    const int last_read = reader_.cards_read();
    reading_past_stop_ = true;
    while (reader_.next_card()) {
    }
    const int unread = reader_.cards_read() - last_read;
    if (unread > 0)
      diagnose(last_read + 1, 1,
               unread == 1 ? fmt::format("card {} is never read: the program stops (STOP) "
                                         "after card {}",
                                         last_read + 1, last_read)
                           : fmt::format("cards {}-{} are never read: the program stops (STOP) "
                                         "after card {}",
                                         last_read + 1, reader_.cards_read(), last_read),
               false);
  }

  std::vector<Statement> statements;
  std::vector<Card> cards;
  std::vector<Diagnostic> diagnostics;

 private:
  // ReadObserver

  void statement(std::string_view label, std::string_view format) override {
    Statement s{std::string(label), std::string(format), ""};
    if (label == "1004") {
      // The walk reads V(2..JV) first, then V(JV2..100), after each IV card.
      s.list = velocity_reads_++ == 0
                   ? fmt::format("(V(I,2),I=2,JV) with JV = {}", ranges_.first_last)
                   : fmt::format("(V(I,2),I=JV2,100) with JV2 = {}", ranges_.second_first);
    }
    statements.push_back(std::move(s));
  }

  void card(int number, const std::string& text) override {
    cards.push_back(Card{number, text, reading_past_stop_ ? -1 : int(statements.size()) - 1, {}});
    check_characters(number, text);
  }

  void field(const fio::FieldRead& read) override {
    cards.at(static_cast<std::size_t>(read.where.card - 1)).fields.push_back(read);
    fields_[read.where.variable] = read.where;
    const fio::FieldLocation& at = read.where;
    const std::string columns = fmt::format("columns {}-{}", at.first_column,
                                            at.first_column + read.edit.width - 1);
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
                       at.variable, at.text, columns, edit, value, read.edit.digits));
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
                       at.variable, at.text, columns, null_value, zero_value));
    }
  }

  void check_characters(int number, const std::string& text) {
    bool tab = false, control = false, non_ascii = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      const int column = static_cast<int>(i) + 1;
      if (c == '\t' && !tab) {
        tab = true;
        diagnose(number, column,
                 fmt::format("a tab in column {}: it is one column, not blanks to a tab stop, "
                             "and no number; punch blanks",
                             column),
                 false);
      } else if ((c < 0x20 || c == 0x7f) && c != '\t' && !control) {
        control = true;
        diagnose(number, column,
                 fmt::format("control character {:#04x} in column {}: a card has none", c,
                             column),
                 false);
      } else if (c >= 0x80 && !non_ascii) {
        non_ascii = true;
        diagnose(number, column,
                 fmt::format("byte {:#04x} in column {} is not ASCII: a card punch has no such "
                             "character, and a UTF-8 character takes more than one column",
                             c, column),
                 false);
      }
    }
    if (text.size() > kCardColumns) {
      std::string_view past(text.data() + kCardColumns, text.size() - kCardColumns);
      std::size_t first = past.find_first_not_of(' ');
      if (first != std::string_view::npos)
        diagnose(number, kCardColumns + 1 + static_cast<int>(first),
                 fmt::format("the card goes on past column 80 (to column {}): a card has 80 "
                             "columns and no FORMAT reads beyond them",
                             text.size()),
                 false);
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
  }

  void string(const core::StringCard& string) override { report(core::string_limits(string)); }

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
    // The linear string's transverse waves travel at c = sqrt(T0*DX/MASS)
    // particles' worth of DX per unit time; the explicit scheme (2.2)-(2.3)
    // needs a wave to cross less than one segment in a step.
    const double mass = constants_.mass, t0 = constants_.reference_tension,
                 dx = constants_.segment, dt = timestep.timestep;
    if (mass != 0 && dx != 0 && t0 * dx / mass > 0) {
      const double c = std::sqrt(t0 * dx / mass);
      const double courant = c * std::fabs(dt) / std::fabs(dx);
      if (courant >= 1)
        warn(fields_["DT"], 0,
             fmt::format("the Courant number c*DT/DX is {:.4g}, not below 1, with c = "
                         "sqrt(T0*DX/MASS) = {:.4g} for the linear law: the scheme is "
                         "unstable and the positions grow to asterisks and NaN",
                         courant, c));
    }
  }

  void velocity_ranges(const core::StringCard&, const core::VelocityCard& ranges) override {
    ranges_ = ranges;
    velocity_reads_ = 0;
    report(core::velocity_limits(ranges));
  }

  void run(const core::ConstantsCard<float>&, const core::StringCard&,
           const core::TimestepCard<float>& timestep, const core::VelocityCard&,
           const std::vector<float>&) override {
    if (timestep.print_interval == 0)  // where run_deck stops, after reading the velocities
      fail(timestep.print_interval_field, core::print_interval_zero_message());
  }

  void report(const std::vector<core::ProgramLimit>& limits) {
    for (const core::ProgramLimit& limit : limits)
      if (limit.stops) fail(limit.field, limit.message);
    for (const core::ProgramLimit& limit : limits) warn(limit.field, 0, limit.message);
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
    diagnostics << fmt::format("solwave: {}:{}:{}: {}: {}\n", name, d.card, d.column,
                               d.error ? "error" : "warning", d.message);
  }
  if (options.listing)
    detail::write_listing(listing, name, options.blank, reader.card_images(), check.statements,
                          check.cards, check.diagnostics);
  return result;
}

}  // namespace solwave::tools
