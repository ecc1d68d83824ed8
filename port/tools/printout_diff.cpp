#include "tools/printout_diff.hpp"

#include <fmt/format.h>

#include <gmpxx.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "fortran_io/deck_error.hpp"
#include "fortran_io/edit_output.hpp"
#include "printout/plain_field.hpp"

namespace solwave::tools {

using printout::PrintoutStream;
using printout::Run;
using printout::Value;
using Item = PrintoutStream::Item;

// Printed values are decimals, and so is the tolerance: they are compared
// as decimals, exactly, never as the binary doubles nearest to them (in
// which 0.23311 - 0.23310 is a little more than 0.00001). Every decimal the
// program or `run --format csv` prints has at most 17 significant digits,
// so it is the shortest decimal of the double read from it, which is how
// it is recovered here.
Decimal::Decimal(double x) {
  if (!std::isfinite(x)) return;  // no decimal: the callers compare numbers only
  // fmt's shortest round trip: "0.2331", "-1e-05", "3.4028235e+38", "120".
  const std::string text = fmt::format("{}", std::fabs(x));
  negative = std::signbit(x);
  exponent = 0;
  bool point = false;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'e'; ++i) {
    if (text[i] == '.') {
      point = true;
      continue;
    }
    if (!(digits.empty() && text[i] == '0')) digits += text[i];
    if (point) --exponent;
  }
  if (i < text.size()) exponent += std::stoi(text.substr(i + 1));
  if (digits.empty()) negative = false, exponent = 0;  // 0 and -0 are one zero
}

std::string Decimal::text(int decimals) const {
  if (exponent > -decimals) {
    // At least `decimals` decimals, as F10.5 prints five.
    Decimal padded = *this;
    if (padded.digits.empty()) padded.digits = "0", padded.negative = false;
    padded.digits.append(static_cast<std::size_t>(exponent + decimals), '0');
    padded.exponent = -decimals;
    return padded.text();
  }
  if (digits.empty()) return "0";
  std::string out = negative ? "-" : "";
  if (exponent >= 0) return out + digits + std::string(static_cast<std::size_t>(exponent), '0');
  const std::size_t after = static_cast<std::size_t>(-exponent);
  if (digits.size() > after)
    return out + digits.substr(0, digits.size() - after) + "." +
           digits.substr(digits.size() - after);
  return out + "0." + std::string(after - digits.size(), '0') + digits;
}

namespace {

// value as an integer count of 10^exponent (exponent at most value's own).
mpz_class scaled(const Decimal& value, int exponent) {
  mpz_class m(value.digits.empty() ? "0" : value.digits, 10), ten = 10, power;
  mpz_pow_ui(power.get_mpz_t(), ten.get_mpz_t(),
             static_cast<unsigned long>(value.exponent - exponent));
  m *= power;
  return value.negative ? mpz_class(-m) : m;
}

// |a - b| as a decimal.
Decimal distance(const Decimal& a, const Decimal& b) {
  const int e = std::min(a.exponent, b.exponent);
  mpz_class d = scaled(a, e) - scaled(b, e);
  d = abs(d);
  Decimal out;
  out.exponent = e;
  out.digits = d == 0 ? "" : d.get_str();
  if (out.digits.empty()) out.exponent = 0;
  // Trailing zeros into the exponent, so that its text is the shortest.
  while (!out.digits.empty() && out.digits.back() == '0') {
    out.digits.pop_back();
    ++out.exponent;
  }
  return out;
}

// a <= b, both of 0 or more.
bool not_above(const Decimal& a, const Decimal& b) {
  const int e = std::min(a.exponent, b.exponent);
  return scaled(a, e) <= scaled(b, e);
}

}  // namespace

Tolerance::Tolerance(double value) : decimal_(value), value_(value) {
  // In units of the fifth decimal, the last that FORMAT 2003 prints, for
  // the comparison of two F10.5 values as integers: floor(tolerance x 10^5),
  // and at most 10^15, more than any two such values differ by.
  const Decimal& t = decimal_;
  if (t.digits.empty()) return;
  const int shift = t.exponent + 5;
  if (shift >= 0 && static_cast<int>(t.digits.size()) + shift > 15) {
    units_ = std::int64_t{1000000000000000};
    return;
  }
  const std::string whole =
      shift >= 0 ? t.digits + std::string(static_cast<std::size_t>(shift), '0')
      : static_cast<int>(t.digits.size()) > -shift
          ? t.digits.substr(0, t.digits.size() - static_cast<std::size_t>(-shift))
          : "0";
  units_ = whole.size() > 15 ? std::int64_t{1000000000000000} : std::stoll(whole);
}

std::string Tolerance::text() const { return decimal_.text(); }

namespace {

// The count of 10^-5 that x is when x is a decimal of at most five
// decimals below 10^10 (a value FORMAT 2003 prints): x is then the double
// nearest to that count over 10^5, which a correctly rounded division gives.
std::optional<std::int64_t> fifth_decimals(double x) {
  if (!(std::fabs(x) < 1e10)) return std::nullopt;
  const double scaled_x = x * 1e5;
  const auto k = static_cast<std::int64_t>(std::llround(scaled_x));
  if (static_cast<double>(k) / 1e5 != x) return std::nullopt;
  return k;
}

}  // namespace

bool Tolerance::holds(double a, double b) const {
  if (const auto ka = fifth_decimals(a), kb = fifth_decimals(b); ka && kb) {
    // d <= tolerance x 10^5 is d <= its floor, d being whole.
    const std::int64_t d = *ka > *kb ? *ka - *kb : *kb - *ka;
    return d <= units_;
  }
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return not_above(distance(Decimal(a), Decimal(b)), decimal_);
}

std::string difference_text(double a, double b, int decimals) {
  return distance(Decimal(a), Decimal(b)).text(decimals);
}

bool same_value(const Value& a, const Value& b, double tolerance) {
  return same_value(a, b, Tolerance(tolerance));
}

bool same_value(const Value& a, const Value& b, const Tolerance& tolerance) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Value::overflow:
    case Value::nan: return true;
    case Value::infinity: return a.value == b.value;
    case Value::absent: return a.text == b.text;
    default: return tolerance.holds(a.value, b.value);
  }
}

namespace {

// How an item is printed: Iw (decimals < 0) or Fw.d.
struct Edit {
  int width, decimals;
};
constexpr Edit kTableEdit{10, 5};

// An exact value (a CSV source's) as the program would print it.
Value as_printed(const Value& exact, Edit edit) {
  if (exact.kind != Value::number) return exact;
  std::string field;
  if (edit.decimals < 0) {
    fio::edit_i(field, static_cast<std::int64_t>(exact.value), edit.width);
  } else {
    // A REAL's shortest decimal (`run --format csv` in single precision)
    // is printed from that REAL, as the program printed it; any other
    // decimal from its double.
    float single = 0;
    const auto [end, error] =
        std::from_chars(exact.text.data(), exact.text.data() + exact.text.size(), single);
    if (error == std::errc() && end == exact.text.data() + exact.text.size() &&
        fmt::format("{}", single) == exact.text)
      fio::edit_f(field, single, edit.width, edit.decimals, fio::Dialect::gfortran);
    else fio::edit_f(field, exact.value, edit.width, edit.decimals, fio::Dialect::gfortran);
  }
  std::optional<Value> printed = printout::parse_field(field);
  return printed ? *printed : exact;
}

// The rule of sameness across sources: an exact value compared with a
// printed one is first printed as the program would; a field whose first
// column a line printer took (Value::absent) is the same as a value
// printed with the same nine columns after it.
bool same_across(const Value& a, bool a_exact, const Value& b, bool b_exact,
                 const Tolerance& tolerance, Edit edit) {
  if (a.kind == Value::absent || b.kind == Value::absent) {
    if (a.kind == Value::absent && b.kind == Value::absent) return a.text == b.text;
    const Value& lost = a.kind == Value::absent ? a : b;
    const Value& other = a.kind == Value::absent ? b : a;
    const bool other_exact = a.kind == Value::absent ? b_exact : a_exact;
    const Value printed = other_exact ? as_printed(other, edit) : other;
    return printed.text.size() == 10 && lost.text.size() == 10 &&
           printed.text.compare(1, 9, lost.text, 1, 9) == 0;
  }
  if (a_exact == b_exact) return same_value(a, b, tolerance);
  return a_exact ? same_value(as_printed(a, edit), b, tolerance)
                 : same_value(a, as_printed(b, edit), tolerance);
}

std::string shown(std::string_view text) {
  const std::size_t first = text.find_first_not_of(' ');
  return fio::printable(first == std::string_view::npos ? std::string_view() : text.substr(first));
}

// Y(I) is particle P(I-1), as the report numbers them.
std::string particle(std::size_t index) { return fmt::format("P{} (Y({}))", index, index + 1); }

std::string timestep_text(const printout::Table& table) {
  return table.timestep_printed ? std::to_string(table.timestep) : std::string("*****");
}

// A CSV field: quoted when it holds a comma or a quote.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A run's tables in order, keyed for matching: the timestep, or after
// every printable timestep the position among the "*****" tables.
long table_key(const printout::Table& table, long& overflowed) {
  return table.timestep_printed ? table.timestep : 100000 + overflowed++;
}

class RunComparison {
 public:
  RunComparison(PrintoutStream& a, PrintoutStream& b, const DiffOptions& options,
                std::ostream& report)
      : a_(a),
        b_(b),
        options_(options),
        tolerance_(options.tolerance),
        report_(report),
        a_exact_(a.run().exact),
        b_exact_(b.run().exact),
        run_a_(a.run_number()),
        run_b_(b.run_number()),
        line_a_(a.run().line),
        line_b_(b.run().line) {}

  // Compares the headers, then the tables; returns the item after the
  // run's last table of each stream.
  std::pair<Item, Item> compare() {
    compare_header(a_.run(), b_.run());
    Item ia = a_.next(), ib = b_.next();
    long overflow_a = 0, overflow_b = 0;
    long key_a = ia == Item::table ? table_key(a_.table_header(), overflow_a) : 0;
    long key_b = ib == Item::table ? table_key(b_.table_header(), overflow_b) : 0;
    while (ia == Item::table || ib == Item::table) {
      const bool both = ia == Item::table && ib == Item::table;
      if (both && key_a == key_b) {
        note_cut(a_, "A");
        note_cut(b_, "B");
        compare_values();
        ++tables_a_, ++tables_b_;
        ia = a_.next(), ib = b_.next();
      } else if (ib != Item::table || (ia == Item::table && key_a < key_b)) {
        note_cut(a_, "A");
        add_only(only_a_, only_a_count_, timestep_text(a_.table_header()));
        ++tables_a_;
        ia = a_.next();
      } else {
        note_cut(b_, "B");
        add_only(only_b_, only_b_count_, timestep_text(b_.table_header()));
        ++tables_b_;
        ib = b_.next();
      }
      key_a = keyed(a_, ia, overflow_a, key_a);
      key_b = keyed(b_, ib, overflow_b, key_b);
    }
    if (tables_a_ != tables_b_)
      notes_.push_back(fmt::format("A has {} tables in this run, B {}", tables_a_, tables_b_));
    note_only("A", only_a_, only_a_count_, tables_a_);
    note_only("B", only_b_, only_b_count_, tables_b_);
    if (size_notes_ > 1)
      notes_.push_back(fmt::format("  (and {} more tables whose counts differ)", size_notes_ - 1));
    return {ia, ib};
  }

  bool same() const { return notes_.empty() && differing_ == 0; }

  void write_summary(bool numbered_alike) const {
    const std::string which = numbered_alike
                                  ? fmt::format("run {}", run_a_)
                                  : fmt::format("run {} of A and run {} of B", run_a_, run_b_);
    if (same()) {
      report_ << fmt::format("{}: the same ({} tables)\n", which, tables_a_);
      return;
    }
    report_ << fmt::format("{} (line {} of A, line {} of B): differs\n", which, line_a_, line_b_);
    for (const std::string& note : notes_) report_ << "  " << note << '\n';
    if (differing_ == 0) return;
    report_ << fmt::format("  {} of {} values differ{}; the first at timestep {}, {}: {} vs {}\n",
                           differing_, compared_,
                           options_.tolerance > 0
                               ? fmt::format(" by more than {}", tolerance_.text())
                               : "",
                           first_.timestep, particle(first_.index), first_.a, first_.b);
    if (largest_.difference > 0)
      report_ << fmt::format("  the largest difference, {}, at timestep {}, {}: {} vs {}\n",
                             largest_.difference_text, largest_.timestep, particle(largest_.index),
                             largest_.a, largest_.b);
    if (kinds_ > 0)
      report_ << fmt::format("  {} of them differ in kind (a number, asterisks, NaN, Infinity)\n",
                             kinds_);
  }

 private:
  struct Place {
    std::string timestep;
    std::size_t index = 0;
    std::string a, b;
    double difference = 0;
    std::string difference_text;  // exact: |a - b| of the two decimals
  };

  // The key of s's table after next() gave item; the old key once the
  // run's tables are done (then unused).
  static long keyed(PrintoutStream& s, Item item, long& overflowed, long previous) {
    return item == Item::table ? table_key(s.table_header(), overflowed) : previous;
  }

  void note_cut(PrintoutStream& s, const char* which) {
    const printout::Table& table = s.table_header();
    if (table.complete) return;
    notes_.push_back(fmt::format(
        "the printout {} ends inside run {}, timestep {} (line {}): {} of its {} values", which,
        s.run_number(), timestep_text(table), table.line, s.values(),
        fio::printable(s.run().n.text.empty() ? "?" : shown(s.run().n.text))));
  }

  void add_only(std::vector<std::string>& list, long& count, std::string timestep) {
    if (list.size() < 5) list.push_back(std::move(timestep));
    ++count;
  }

  void note_only(const char* which, const std::vector<std::string>& list, long count, long total) {
    if (count == 0) return;
    std::string text;
    for (std::size_t i = 0; i < list.size(); ++i) text += (i ? ", " : "") + list[i];
    if (count > static_cast<long>(list.size())) text += ", ...";
    notes_.push_back(fmt::format("{} of the {} tables of {} are not in the other: timestep {}",
                                 count, total, which, text));
  }

  void compare_item(const char* name, const Value& a, const Value& b, Edit edit) {
    if (a.kind == Value::absent && a.text.empty()) return;  // not in a CSV source
    if (b.kind == Value::absent && b.text.empty()) return;
    if (!same_across(a, a_exact_, b, b_exact_, tolerance_, edit))
      notes_.push_back(fmt::format("header: {}= {} vs {}", name, shown(a.text), shown(b.text)));
  }

  void compare_header(const Run& a, const Run& b) {
    compare_item("N", a.n, b.n, {3, -1});
    compare_item("TENSION FORMULA", a.tension_formula, b.tension_formula, {1, -1});
    compare_item("MASS", a.mass, b.mass, {5, 3});
    compare_item("T0", a.t0, b.t0, {4, 1});
    compare_item("ALPHA", a.alpha, b.alpha, {6, 3});
    compare_item("G", a.g, b.g, {4, 1});
    compare_item("EPS", a.eps, b.eps, {4, 2});
    compare_item("DT", a.dt, b.dt, {7, 5});
    compare_item("DX", a.dx, b.dx, {5, 3});
    if (a.exact || b.exact) return;  // a CSV table has no pages and no VELOCITIES
    // A page eject belongs to the printout's layout of strings, not to a
    // run: compared for whole printouts only, not for runs --run picks.
    if (options_.run_a == 0 && a.new_page != b.new_page)
      notes_.push_back(a.new_page ? "A has a new page before it, B has none"
                                  : "A has no new page before it, B has one");
    if (a.velocities.size() != b.velocities.size())
      notes_.push_back(fmt::format("VELOCITIES: {} values in A, {} in B", a.velocities.size(),
                                   b.velocities.size()));
    for (std::size_t i = 0; i < std::min(a.velocities.size(), b.velocities.size()); ++i)
      if (!same_value(a.velocities[i], b.velocities[i], tolerance_)) {
        notes_.push_back(fmt::format("VELOCITIES: value {} is {} vs {}", i + 1,
                                     shown(a.velocities[i].text), shown(b.velocities[i].text)));
        break;
      }
  }

  void compare_values() {
    const printout::Table& table = a_.table_header();
    const std::size_t na = a_.values(), nb = b_.values();
    const std::string timestep = timestep_text(table);
    if (na != nb && (a_.table_header().complete && b_.table_header().complete)) {
      if (size_notes_++ == 0)
        notes_.push_back(fmt::format("timestep {}: {} values in A, {} in B", timestep, na, nb));
    }
    const std::size_t n = std::min(na, nb);
    compared_ += static_cast<long>(n);
    ++table_index_;
    if (a_exact_ || b_exact_) {
      for (std::size_t i = 0; i < n; ++i) compare_value(i, table, timestep);
      return;
    }
    // Printed tables: the same ten columns are the same value, whatever the
    // tolerance, so only the records whose text differs are looked into.
    const std::string_view fa = a_.fields().substr(0, n * 10), fb = b_.fields().substr(0, n * 10);
    if (fa == fb) return;
    // No tolerance: the printed numbers decide, ten fields at a time when
    // every field of both tables has the common shape.
    const bool exact_only = options_.tolerance == 0;
    const bool plain = exact_only && a_.plain() && b_.plain();
    for (std::size_t first = 0; first < n; first += 10) {
      const std::size_t last = std::min(n, first + 10);
      if (plain && last - first == 10) {
        if (printout::same_plain_records(fa.data() + first * 10, fb.data() + first * 10)) continue;
      } else if (fa.compare(first * 10, (last - first) * 10, fb, first * 10, (last - first) * 10) ==
                 0) {
        continue;
      }
      for (std::size_t i = first; i < last; ++i) {
        const char* x = fa.data() + i * 10;
        const char* y = fb.data() + i * 10;
        if (std::memcmp(x, y, 10) == 0) continue;
        if (exact_only && printout::same_plain_f10_5(x, y)) continue;
        double u = 0, v = 0;
        if (a_.number(i, u) == Value::number && b_.number(i, v) == Value::number &&
            tolerance_.holds(u, v))
          continue;
        compare_value(i, table, timestep);
      }
    }
  }

  // Value i of the two tables, by the rules of sameness; a difference is
  // counted and reported.
  void compare_value(std::size_t i, const printout::Table& table, const std::string& timestep) {
    const Value x = a_.value(i), y = b_.value(i);
    if (same_across(x, a_exact_, y, b_exact_, tolerance_, kTableEdit)) return;
    Place place{timestep, i, shown(x.text), shown(y.text), 0};
    const Value px = a_exact_ && !b_exact_ ? as_printed(x, kTableEdit) : x;
    const Value py = b_exact_ && !a_exact_ ? as_printed(y, kTableEdit) : y;
    const bool numbers = px.kind == Value::number && py.kind == Value::number;
    if (numbers) {
      place.difference = std::fabs(px.value - py.value);
      place.difference_text = difference_text(px.value, py.value, 5);
    } else if (px.kind != py.kind) ++kinds_;
    if (differing_++ == 0) first_ = place;
    if (place.difference > largest_.difference) largest_ = place;
    if (options_.all)
      report_ << fmt::format("  difference: run {}{}, timestep {}, {}: {} vs {}\n", run_a_,
                             run_a_ == run_b_ ? "" : fmt::format(" (B: run {})", run_b_), timestep,
                             particle(i), place.a, place.b);
    if (options_.csv)
      *options_.csv << fmt::format("{},{},{},{},{},{},{},{}\n", run_a_, run_b_, table_index_,
                                   table.timestep_printed ? timestep : "", i, csv_field(place.a),
                                   csv_field(place.b),
                                   numbers ? difference_text(px.value, py.value) : "");
  }

  PrintoutStream &a_, &b_;
  const DiffOptions& options_;
  Tolerance tolerance_;
  std::ostream& report_;
  bool a_exact_, b_exact_;
  int run_a_, run_b_, line_a_, line_b_;
  std::vector<std::string> notes_, only_a_, only_b_;
  long only_a_count_ = 0, only_b_count_ = 0, tables_a_ = 0, tables_b_ = 0, size_notes_ = 0,
       table_index_ = 0;
  long compared_ = 0, differing_ = 0, kinds_ = 0;
  Place first_, largest_;
};

// Moves s on to run `number` (its Item::run), or throws DiffError.
Item seek_run(PrintoutStream& s, Item item, int number, const char* which) {
  while (item != Item::end && !(item == Item::run && s.run_number() == number)) item = s.next();
  if (item == Item::end)
    throw DiffError(s.name(), fmt::format("there is no run {} in {} (it has {} runs)", number,
                                          which, s.run_number()));
  return item;
}

// Passes over the rest of the runs of s, counting them.
Item skip_run(PrintoutStream& s, Item item) {
  while (item == Item::table) item = s.next();
  return item;
}

}  // namespace

bool diff_printouts(PrintoutStream& a, PrintoutStream& b, const DiffOptions& options,
                    std::ostream& report) {
  Item ia = a.next(), ib = b.next();  // both are printouts before a word is written
  if (options.run_a > 0) {
    ia = seek_run(a, ia, options.run_a, "A");
    ib = seek_run(b, ib, options.run_b, "B");
  }
  report << fmt::format("A: {}\nB: {}\n", fio::printable(a.name()), fio::printable(b.name()));
  bool same = true;
  if (options.run_a > 0) {
    RunComparison comparison(a, b, options, report);
    comparison.compare();
    comparison.write_summary(options.run_a == options.run_b);
    same = comparison.same();
  } else {
    while (ia == Item::run && ib == Item::run) {
      RunComparison comparison(a, b, options, report);
      std::tie(ia, ib) = comparison.compare();
      comparison.write_summary(true);
      same = same && comparison.same();
    }
    for (; ia == Item::run; ia = skip_run(a, a.next())) {
      report << fmt::format("run {} (line {} of A): only in A\n", a.run_number(), a.run().line);
      same = false;
    }
    for (; ib == Item::run; ib = skip_run(b, b.next())) {
      report << fmt::format("run {} (line {} of B): only in B\n", b.run_number(), b.run().line);
      same = false;
    }
    report << fmt::format("A has {} run{}, B {}\n", a.run_number(), a.run_number() == 1 ? "" : "s",
                          b.run_number());
  }
  report << (same ? "the same printout" : "the printouts differ")
         << (options.tolerance > 0
                 ? fmt::format(" (tolerance {})", Tolerance(options.tolerance).text())
                 : "")
         << '\n';
  return same;
}

}  // namespace solwave::tools
