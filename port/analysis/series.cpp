#include "analysis/series.hpp"

#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <utility>

#include "core/run_deck.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/printer.hpp"
#include "printout/printout_reader.hpp"

namespace solwave::analysis {

const Snapshot* RunSeries::find(int k) const {
  for (const Snapshot& snapshot : snapshots)
    if (snapshot.timestep == k) return &snapshot;
  return nullptr;
}

InputKind detect_input(std::string_view text) {
  const std::string_view first = text.substr(0, text.find('\n'));
  if (first == "1" || first == "1\r") return InputKind::printout;
  if (text.starts_with(" TIMESTEP=") || text.find("\n TIMESTEP=") != std::string_view::npos)
    return InputKind::printout;
  return InputKind::deck;
}

namespace {

// The value of "KEY=VALUE" in an energy line, or nullopt.
std::optional<double> field_of(std::string_view line, std::string_view key) {
  const std::string needle = " " + std::string(key) + "=";
  const std::size_t at = line.find(needle);
  if (at == std::string_view::npos) return std::nullopt;
  const char* first = line.data() + at + needle.size();
  double value = 0;
  const auto [end, error] = std::from_chars(first, line.data() + line.size(), value);
  if (error != std::errc()) return std::nullopt;
  return value;
}

// The lines "# energy run=R timestep=K ... total=E" of core/energy.hpp.
std::map<std::pair<int, int>, double> energy_lines(std::string_view text) {
  std::map<std::pair<int, int>, double> energies;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (!line.starts_with("# energy ")) continue;
    const auto run = field_of(line, "run"), k = field_of(line, "timestep"),
               total = field_of(line, "total");
    if (run && k && total) energies[{int(*run), int(*k)}] = *total;
  }
  return energies;
}

Series from_printout(const printout::Printout& printout,
                     const std::map<std::pair<int, int>, double>& energies, InputKind kind) {
  Series series;
  series.kind = kind;
  int number = 0;
  for (const printout::Run& run : printout.runs) {
    RunSeries r;
    r.number = ++number;
    // N > 999 overflows its I3 field: then the tables say how many.
    r.particles = std::isfinite(run.n.value) ? static_cast<int>(run.n.value)
                  : run.tables.empty()       ? 0
                                             : static_cast<int>(run.tables.front().y.size());
    r.eps = run.eps.value;
    r.timestep = run.dt.value;
    r.segment = run.dx.value;
    r.mass = run.mass.value;
    r.reference_tension = run.t0.value;
    for (const printout::Table& table : run.tables) {
      Snapshot snapshot;
      snapshot.timestep = table.timestep;
      snapshot.y.reserve(table.y.size());
      for (const printout::Value& value : table.y) snapshot.y.push_back(value.value);
      if (auto e = energies.find({r.number, table.timestep}); e != energies.end())
        snapshot.energy = e->second;
      r.snapshots.push_back(std::move(snapshot));
    }
    series.runs.push_back(std::move(r));
  }
  return series;
}

}  // namespace

Series read_series(std::string_view text, const std::string& name, std::ostream& warnings) {
  if (detect_input(text) == InputKind::printout)
    return from_printout(printout::read_printout(text, name), {}, InputKind::printout);

  // The deck through the core, as `solwave run --energy` prints it.
  std::istringstream deck{std::string(text)};
  fio::CardReader cards(deck, name, fio::BlankMode::null);
  fio::Printer printer(fio::Dialect::gfortran);
  core::DeckOptions options;
  options.energy = true;
  core::run_deck(cards, printer, options, warnings);
  return from_printout(printout::read_printout(printer.text(), name + " (run)"),
                       energy_lines(printer.text()), InputKind::deck);
}

std::string read_input(const std::string& path) {
  if (path == "-")
    return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw InputError(std::string("cannot read: ") + std::strerror(errno));
  return text.str();
}

}  // namespace solwave::analysis
