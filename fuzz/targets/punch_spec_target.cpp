// The punch spec reader under arbitrary text (fuzz/targets.hpp): YAML or
// JSON read by yaml-cpp, then punched and checked.
//   - read_spec and punch_deck either give a deck or throw PunchError:
//     no other exception (yaml-cpp's own, std::stoi's) gets out;
//   - a PunchError is placed at the spec ("fuzz.yaml") or at one of its
//     lines ("fuzz.yaml:LINE", LINE from 1 to one past the last), and its
//     message is one line of printable ASCII, whatever bytes the spec holds;
//   - a punched deck is cards of at most 80 printable columns, every field
//     punched so that check finds nothing about the punching (a point in
//     every F field, no inner blanks, no comma): only what the values cause.
#include <algorithm>
#include <sstream>
#include <string>

#include "fuzz/targets/checks.hpp"
#include "tools/deck_check.hpp"
#include "tools/punch.hpp"

namespace solwave::fuzz {

namespace {

bool printable(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f;
  });
}

void check_punch_error(const tools::PunchError& error, const std::string& spec) {
  const std::string what = error.what(), where = error.where();
  require(!what.empty() && printable(what), "a punch error that does not print: " + what);
  require(printable(where), "a punch error's place that does not print: " + where);
  if (where == "fuzz.yaml") return;
  require(where.rfind("fuzz.yaml:", 0) == 0, "a punch error at \"" + where + "\"");
  const std::string line = where.substr(10);
  require(!line.empty() && line.size() < 9 &&
              line.find_first_not_of("0123456789") == std::string::npos,
          "a punch error at \"" + where + "\"");
  const long lines = 1 + std::count(spec.begin(), spec.end(), '\n');
  const long at = std::stol(line);
  require(at >= 1 && at <= lines + 1,
          "a punch error at line " + line + " of " + std::to_string(lines));
}

}  // namespace

int punch_spec_target(const std::uint8_t* data, std::size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  std::string deck;
  try {
    deck = tools::punch_deck(tools::read_spec(spec, "fuzz.yaml"));
  } catch (const tools::PunchError& error) {
    check_punch_error(error, spec);
    return 0;
  }
  std::istringstream cards(deck);
  for (std::string card; std::getline(cards, card);)
    require(card.size() <= 80 && printable(card), "a punched card that is no card: " + card);
  std::istringstream in(deck);
  std::ostringstream listing, diagnostics;
  tools::CheckOptions options;
  options.listing = false;
  tools::check_deck(in, "fuzz.deck", options, listing, diagnostics);
  std::istringstream lines(diagnostics.str());
  for (std::string line; std::getline(lines, line);)
    require(line.find("has no decimal point") == std::string::npos &&
                line.find("a comma in column") == std::string::npos &&
                line.find("with blanks ignored") == std::string::npos &&
                line.find("end of deck") == std::string::npos,
            "check finds the punching wrong: " + line);
  return 0;
}

}  // namespace solwave::fuzz
