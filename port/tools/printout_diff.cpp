#include "tools/printout_diff.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <vector>

namespace solwave::tools {

using printout::Run;
using printout::Table;
using printout::Value;

bool same_value(const Value& a, const Value& b, double tolerance) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Value::overflow:
    case Value::nan:
      return true;
    case Value::infinity:
      return a.value == b.value;
    default:
      return std::fabs(a.value - b.value) <= tolerance;
  }
}

namespace {

std::string shown(const Value& value) {
  std::string text = value.text;
  text.erase(0, text.find_first_not_of(' '));
  return text;
}

// Y(I) is particle P(I-1), as the report numbers them.
std::string particle(std::size_t index) { return fmt::format("P{} (Y({}))", index, index + 1); }

class RunComparison {
 public:
  RunComparison(const Run& a, const Run& b, double tolerance) : tolerance_(tolerance) {
    compare_header(a, b);
    compare_tables(a, b);
  }

  bool same() const { return notes_.empty() && differing_ == 0; }

  void report(std::ostream& out, std::size_t number, const Run& a, const Run& b) const {
    if (same()) {
      out << fmt::format("run {}: the same ({} tables)\n", number, a.tables.size());
      return;
    }
    out << fmt::format("run {} (line {} of A, line {} of B): differs\n", number, a.line, b.line);
    for (const std::string& note : notes_) out << "  " << note << '\n';
    if (differing_ == 0) return;
    out << fmt::format("  {} of {} values differ{}; the first at timestep {}, {}: {} vs {}\n",
                       differing_, compared_,
                       tolerance_ > 0 ? fmt::format(" by more than {}", tolerance_) : "",
                       first_.timestep, particle(first_.index), first_.a, first_.b);
    if (largest_.difference > 0)
      out << fmt::format("  the largest difference, {:.5f}, at timestep {}, {}: {} vs {}\n",
                         largest_.difference, largest_.timestep, particle(largest_.index),
                         largest_.a, largest_.b);
    if (kinds_ > 0)
      out << fmt::format("  {} of them differ in kind (a number, asterisks, NaN, Infinity)\n",
                         kinds_);
  }

 private:
  struct Place {
    int timestep = 0;
    std::size_t index = 0;
    std::string a, b;
    double difference = 0;
  };

  void compare_header(const Run& a, const Run& b) {
    const std::pair<const char*, const Value Run::*> items[] = {
        {"N", &Run::n},         {"TENSION FORMULA", &Run::tension_formula},
        {"MASS", &Run::mass},   {"T0", &Run::t0},
        {"ALPHA", &Run::alpha}, {"G", &Run::g},
        {"EPS", &Run::eps},     {"DT", &Run::dt},
        {"DX", &Run::dx}};
    for (const auto& [name, member] : items)
      if (!same_value(a.*member, b.*member, tolerance_))
        notes_.push_back(fmt::format("header: {}= {} vs {}", name, shown(a.*member),
                                     shown(b.*member)));
    if (a.new_page != b.new_page)
      notes_.push_back(fmt::format("A {} a new page before it, B {}",
                                   a.new_page ? "has" : "has no", a.new_page ? "has none" : "has"));
    if (a.velocities.size() != b.velocities.size())
      notes_.push_back(fmt::format("VELOCITIES: {} values in A, {} in B", a.velocities.size(),
                                   b.velocities.size()));
    for (std::size_t i = 0; i < std::min(a.velocities.size(), b.velocities.size()); ++i)
      if (!same_value(a.velocities[i], b.velocities[i], tolerance_)) {
        notes_.push_back(fmt::format("VELOCITIES: value {} is {} vs {}", i + 1,
                                     shown(a.velocities[i]), shown(b.velocities[i])));
        break;
      }
  }

  void compare_tables(const Run& a, const Run& b) {
    std::map<int, const Table*> in_b;
    for (const Table& table : b.tables) in_b.emplace(table.timestep, &table);
    std::vector<int> only_a, only_b;
    std::map<int, bool> matched;
    for (const Table& table : a.tables) {
      auto found = in_b.find(table.timestep);
      if (found == in_b.end() || matched[table.timestep]) {
        only_a.push_back(table.timestep);
        continue;
      }
      matched[table.timestep] = true;
      compare_values(table, *found->second);
    }
    for (const Table& table : b.tables)
      if (!matched.count(table.timestep)) only_b.push_back(table.timestep);
    note_timesteps("A", only_a, a.tables.size());
    note_timesteps("B", only_b, b.tables.size());
  }

  void note_timesteps(const char* which, const std::vector<int>& timesteps, std::size_t total) {
    if (timesteps.empty()) return;
    std::string list;
    for (std::size_t i = 0; i < std::min<std::size_t>(timesteps.size(), 5); ++i)
      list += (i ? ", " : "") + std::to_string(timesteps[i]);
    if (timesteps.size() > 5) list += ", ...";
    notes_.push_back(fmt::format("{} of the {} tables of {} are not in the other: timestep {}",
                                 timesteps.size(), total, which, list));
  }

  void compare_values(const Table& a, const Table& b) {
    if (a.y.size() != b.y.size())
      notes_.push_back(fmt::format("timestep {}: {} values in A, {} in B", a.timestep,
                                   a.y.size(), b.y.size()));
    for (std::size_t i = 0; i < std::min(a.y.size(), b.y.size()); ++i) {
      ++compared_;
      const Value &x = a.y[i], &y = b.y[i];
      if (same_value(x, y, tolerance_)) continue;
      Place place{a.timestep, i, shown(x), shown(y), 0};
      if (x.kind == Value::number && y.kind == Value::number)
        place.difference = std::fabs(x.value - y.value);
      else if (x.kind != y.kind)
        ++kinds_;
      if (differing_++ == 0) first_ = place;
      if (place.difference > largest_.difference) largest_ = place;
    }
  }

  double tolerance_;
  std::vector<std::string> notes_;
  long compared_ = 0, differing_ = 0, kinds_ = 0;
  Place first_, largest_;
};

}  // namespace

bool diff_printouts(const printout::Printout& a, const std::string& a_name,
                    const printout::Printout& b, const std::string& b_name,
                    const DiffOptions& options, std::ostream& report) {
  report << fmt::format("A: {}, {} runs\nB: {}, {} runs\n", a_name, a.runs.size(), b_name,
                        b.runs.size());
  bool same = a.runs.size() == b.runs.size();
  const std::size_t common = std::min(a.runs.size(), b.runs.size());
  for (std::size_t r = 0; r < common; ++r) {
    RunComparison comparison(a.runs[r], b.runs[r], options.tolerance);
    comparison.report(report, r + 1, a.runs[r], b.runs[r]);
    same = same && comparison.same();
  }
  for (std::size_t r = common; r < a.runs.size(); ++r)
    report << fmt::format("run {} (line {} of A): only in A\n", r + 1, a.runs[r].line);
  for (std::size_t r = common; r < b.runs.size(); ++r)
    report << fmt::format("run {} (line {} of B): only in B\n", r + 1, b.runs[r].line);
  report << (same ? "the same printout" : "the printouts differ")
         << (options.tolerance > 0 ? fmt::format(" (tolerance {})", options.tolerance) : "")
         << '\n';
  return same;
}

}  // namespace solwave::tools
