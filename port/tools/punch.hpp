// `solwave punch`: a correctly punched deck from named values. Every value
// is kept as the decimal text it was given and punched so that the
// program's READ gives back exactly the REAL (or INTEGER) that decimal
// denotes: right-justified, with an explicit decimal point in each F field,
// no inner blanks, so that it also reads the same with blanks as zeros.
//
// One header for its three parts: the spec read from a file (spec_file.cpp),
// each value punched into its field (punch_values.cpp), and the cards of
// the deck around the values, chained by the program's IF chain
// (punch_cards.cpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fortran_io/placed_error.hpp"

namespace solwave::tools {

// How a run is reached from the one before it, by the program's IF chain
// after statement 180.
enum class Chain {
  automatic,   // the least that the values changed need (see punch_cards.cpp)
  velocities,  // IV = 0: GO TO 15, new velocity cards, the same time step
  timestep,    // ITEPS = 0: GO TO 9, a new time-step card
  string,      // IEND = 0: GO TO 5, a new string card and a new page
};

// One run. Each value unset is the previous run's (the first run's
// defaults are below): a run names only what changes.
struct RunSpec {
  Chain chain = Chain::automatic;                    // ignored for the first run
  std::optional<std::string> n, iten;                // READ 1001 N,ITEN
  std::optional<std::string> dt, eps, kmax, iprint;  // READ 1002
  // v1, v2, ... (V(2..JV)): JV is 1 + their number unless jv is given,
  // which pads them with zeros up to V(JV).
  std::optional<std::vector<std::string>> left;
  // ..., v98, v99 (V(JV2..100)), ending at v99: JV2 is 101 - their number
  // unless jv2 is given, which puts zeros before them from V(JV2).
  std::optional<std::vector<std::string>> right;
  std::optional<std::string> jv, jv2;
  std::string where;  // for messages: "SPEC:LINE" of the run in a spec file, or ""
  // "SPEC:LINE" of each value given in a spec file, by its name ("dt"), for
  // a message about that value.
  std::map<std::string, std::string> where_of;
};

struct DeckSpec {
  // READ 1003: section 3 of the report.
  std::string mass = ".01", g = "0", alpha = "0", dx = ".02", t0 = "10";
  std::vector<RunSpec> runs;
  std::string where;                            // for messages about the constants
  std::map<std::string, std::string> where_of;  // "SPEC:LINE" of each constant given ("mass")
};

// The first run's defaults for what it does not name: N = 101 (n = 100 of
// section 3), ITEN = 1, DT = .001, EPS = 0, no velocities. KMAX and IPRINT
// have none.
RunSpec first_run_defaults();

// A value that cannot be punched, or a spec that makes no deck. what() is
// the message alone, e.g. "N = 123456 does not fit in I5 ..."; where() is
// the spec's "FILE:LINE" it concerns, or "" for a command-line value.
class PunchError : public fio::PlacedError {
 public:
  using PlacedError::PlacedError;
};

// The deck, one card a line, each ended by "\n"; a blank card is "".
std::string punch_deck(const DeckSpec& spec);

// The text punched for one value, without its leading blanks: the field's
// characters that read back as the decimal given. Exposed for the tests.
std::string punch_real(const std::string& decimal, int width, int digits,
                       const std::string& variable);
std::string punch_integer(const std::string& decimal, int width, const std::string& variable);

// Reads a spec file: YAML, or JSON (a subset of YAML). name is for messages.
DeckSpec read_spec(const std::string& text, const std::string& name);

}  // namespace solwave::tools
