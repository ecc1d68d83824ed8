// The deck around the values: the cards the program reads, in its order
// (deck/deck_walk.hpp), with IV, ITEPS and IEND punched so that its IF
// chain after statement 180 reaches each run of the spec in turn:
//
//   IF(IV.EQ.0) GO TO 15      the next run is chained by new velocities
//   IF(ITEPS.EQ.0) GO TO 9    the run after this time step's runs, by a new time step
//   IF(IEND.EQ.0) GO TO 5     the run after this string's runs, by a new string
//   STOP                      after the last run, IV = ITEPS = IEND = 1
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "program/facts.hpp"
#include "tools/punch.hpp"

namespace solwave::tools {

namespace {

constexpr int kSecondVelocitiesLast = program::kSecondVelocitiesLast;
constexpr int kVelocitiesPerCard = program::kVelocitiesPerCard;

// One run with every value resolved and punched (the field's text without
// its leading blanks).
struct Resolved {
  Chain chain = Chain::string;
  std::string where;
  std::string n, iten, dt, eps, kmax, iprint;  // punched
  std::vector<std::string> left, right;        // as given
  bool jv_given = false, jv2_given = false;
  std::string jv_text, jv2_text;  // as given
  int jv = 1, jv2 = 101;
  std::vector<std::string> first_velocities, second_velocities;  // punched, V(2..JV), V(JV2..100)
};

const char* chain_name(Chain chain) {
  switch (chain) {
    case Chain::velocities: return "velocities";
    case Chain::timestep: return "timestep";
    default: return "string";
  }
}

std::string right_justified(const std::string& text, int width) {
  return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

void add_card(std::string& deck, std::string card) {
  card.erase(card.find_last_not_of(' ') + 1);  // a card ends at its last mark
  deck += card;
  deck += '\n';
}

class DeckPuncher {
 public:
  explicit DeckPuncher(const DeckSpec& spec) : spec_(spec) {}

  std::string punch() {
    if (spec_.runs.empty()) throw PunchError(spec_.where, "no run to punch");
    const auto constant = [&](const std::string& key, const std::string& value,
                              const char* variable) {
      return at(spec_.where_of, key, [&] { return punch_real(value, 10, 5, variable); });
    };
    constants_ = {constant("mass", spec_.mass, "MASS"), constant("g", spec_.g, "G"),
                  constant("alpha", spec_.alpha, "ALPHA"), constant("dx", spec_.dx, "DX"),
                  constant("t0", spec_.t0, "T0")};
    RunSpec previous = first_run_defaults();
    Resolved last;
    for (std::size_t i = 0; i < spec_.runs.size(); ++i) {
      try {
        runs_.push_back(resolve(spec_.runs[i], previous, i == 0 ? nullptr : &last));
      } catch (const PunchError& error) {
        throw PunchError(error.where().empty() ? spec_.runs[i].where : error.where(),
                         spec_.runs.size() == 1 ? std::string(error.what())
                                                : fmt::format("run {}: {}", i + 1, error.what()));
      }
      last = runs_.back();
    }
    return cards();
  }

 private:
  // A value refused is placed at the line that gave it, when a spec did.
  template <class Punch>
  static std::string at(const std::map<std::string, std::string>& where_of, const std::string& key,
                        Punch punch) {
    try {
      return punch();
    } catch (const PunchError& error) {
      const auto found = where_of.find(key);
      if (!error.where().empty() || found == where_of.end()) throw;
      throw PunchError(found->second, error.what());
    }
  }

  // The run's values: its own, else the previous run's.
  Resolved resolve(const RunSpec& run, RunSpec& previous, const Resolved* last) {
    for (const auto& [key, where] : run.where_of) previous.where_of[key] = where;
    auto take = [](const auto& mine, auto& theirs) {
      if (mine) theirs = mine;
    };
    take(run.n, previous.n);
    take(run.iten, previous.iten);
    take(run.dt, previous.dt);
    take(run.eps, previous.eps);
    take(run.kmax, previous.kmax);
    take(run.iprint, previous.iprint);
    // A list given without its bound derives the bound anew.
    if (run.left) {
      previous.left = run.left;
      previous.jv = run.jv;
    } else {
      take(run.jv, previous.jv);
    }
    if (run.right) {
      previous.right = run.right;
      previous.jv2 = run.jv2;
    } else {
      take(run.jv2, previous.jv2);
    }
    if (!previous.kmax) throw PunchError("", "KMAX is not given (kmax, or --kmax)");
    if (!previous.iprint) throw PunchError("", "IPRINT is not given (iprint, or --iprint)");

    Resolved r;
    r.where = run.where;
    const auto& where_of = previous.where_of;
    const auto integer = [&](const char* key, const std::string& value, const char* variable) {
      return at(where_of, key, [&] { return punch_integer(value, 5, variable); });
    };
    const auto real = [&](const char* key, const std::string& value, const char* variable) {
      return at(where_of, key, [&] { return punch_real(value, 10, 5, variable); });
    };
    r.n = integer("n", *previous.n, "N");
    r.iten = integer("iten", *previous.iten, "ITEN");
    r.dt = real("dt", *previous.dt, "DT");
    r.eps = real("eps", *previous.eps, "EPS");
    r.kmax = integer("kmax", *previous.kmax, "KMAX");
    r.iprint = integer("iprint", *previous.iprint, "IPRINT");
    r.left = previous.left.value_or(std::vector<std::string>{});
    r.right = previous.right.value_or(std::vector<std::string>{});
    r.jv = previous.jv ? std::stoi(integer("jv", *previous.jv, "JV"))
                       : 1 + static_cast<int>(r.left.size());
    r.jv2 = previous.jv2 ? std::stoi(integer("jv2", *previous.jv2, "JV2"))
                         : kSecondVelocitiesLast + 1 - static_cast<int>(r.right.size());
    r.jv2_given = previous.jv2.has_value();
    punch_velocities(r);
    r.chain = last ? chain_of(run.chain, *last, r) : Chain::string;
    return r;
  }

  // V(2..JV): v1, v2, ... then zeros; V(JV2..100): zeros, then ..., v99.
  static void punch_velocities(Resolved& r) {
    const std::size_t first_count = static_cast<std::size_t>(std::max(r.jv - 1, 0));
    const std::size_t second_count =
        static_cast<std::size_t>(std::max(kSecondVelocitiesLast + 1 - r.jv2, 0));
    if (r.left.size() > first_count)
      throw PunchError("", fmt::format("{} left velocities (v1...) are given, but JV = {} reads "
                                       "{} (V(2..JV))",
                                       r.left.size(), r.jv, first_count));
    if (r.right.size() > second_count)
      throw PunchError("", fmt::format("{} right velocities (...v99) are given, but JV2 = {} "
                                       "reads {} (V(JV2..100))",
                                       r.right.size(), r.jv2, second_count));
    for (std::size_t k = 0; k < first_count; ++k) {
      const int i = 2 + static_cast<int>(k);
      r.first_velocities.push_back(punch_real(k < r.left.size() ? r.left[k] : "0", 5, 0,
                                              fmt::format("v{} (V({},2))", i - 1, i)));
    }
    const std::size_t zeros = second_count - r.right.size();
    // V(1,2) is the velocity of P0, the fixed left end: a value there is
    // read and never used. 100 right values would make JV2 = 1 and lose
    // the first; an explicit JV2 = 1 is the program's to read, as given.
    if (!r.jv2_given && r.jv2 <= 1 && zeros == 0 && !r.right.empty() &&
        std::strtod(r.right.front().c_str(), nullptr) != 0)
      throw PunchError("", fmt::format("{} right velocities (...v99) reach V(1,2), the velocity "
                                       "of P0, the fixed left end, which the program never "
                                       "uses: give at most 99 (V(2..100), P1..P99)",
                                       r.right.size()));
    for (std::size_t k = 0; k < second_count; ++k) {
      const int i = r.jv2 + static_cast<int>(k);
      r.second_velocities.push_back(punch_real(k < zeros ? "0" : r.right[k - zeros], 5, 0,
                                               fmt::format("v{} (V({},2))", i - 1, i)));
    }
  }

  // The chain from the run before: the one asked for, which must keep what
  // it does not read again, or the least one that reads every change.
  static Chain chain_of(Chain asked, const Resolved& last, const Resolved& r) {
    std::string string_change, timestep_change;
    auto compare = [](std::string& change, const char* name, const std::string& a,
                      const std::string& b) {
      if (change.empty() && a != b) change = fmt::format("{} changes from {} to {}", name, a, b);
    };
    compare(string_change, "N", last.n, r.n);
    compare(string_change, "ITEN", last.iten, r.iten);
    compare(timestep_change, "DT", last.dt, r.dt);
    compare(timestep_change, "EPS", last.eps, r.eps);
    compare(timestep_change, "KMAX", last.kmax, r.kmax);
    compare(timestep_change, "IPRINT", last.iprint, r.iprint);
    if (asked == Chain::automatic)
      return !string_change.empty()     ? Chain::string
             : !timestep_change.empty() ? Chain::timestep
                                        : Chain::velocities;
    if (asked != Chain::string && !string_change.empty())
      throw PunchError("", fmt::format("chain {} reads no new string card, but {}",
                                       chain_name(asked), string_change));
    if (asked == Chain::velocities && !timestep_change.empty())
      throw PunchError("", fmt::format("chain velocities reads no new time-step card, but {}",
                                       timestep_change));
    return asked;
  }

  std::string cards() const {
    std::string deck;
    std::string card;
    for (const std::string& value : constants_) card += right_justified(value, 10);
    add_card(deck, card);  // READ 1003
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      const Resolved& r = runs_[i];
      if (i == 0 || r.chain == Chain::string)  // READ 1001 N,ITEN,IEND
        add_card(deck, right_justified(r.n, 5) + right_justified(r.iten, 5) +
                           right_justified(flag(next_of_kind(i, Chain::string)), 5));
      if (i == 0 || r.chain != Chain::velocities)  // READ 1002
        add_card(deck, right_justified(r.dt, 10) + right_justified(r.eps, 10) +
                           right_justified(flag(next_of_kind(i, Chain::timestep)), 5) +
                           right_justified(r.kmax, 5) + right_justified(r.iprint, 5));
      const bool more_velocities = i + 1 < runs_.size() && runs_[i + 1].chain == Chain::velocities;
      add_card(deck, right_justified(more_velocities ? "0" : "1", 5) +  // READ 1001 IV,JV,JV2
                         right_justified(std::to_string(r.jv), 5) +
                         right_justified(std::to_string(r.jv2), 5));
      add_velocity_cards(deck, r.first_velocities);
      add_velocity_cards(deck, r.second_velocities);
    }
    return deck;
  }

  // Whether the run that follows the group of run i reached without
  // reading a card of this kind is chained by one: ITEPS or IEND = 0.
  bool next_of_kind(std::size_t i, Chain kind) const {
    for (std::size_t j = i + 1; j < runs_.size(); ++j) {
      const Chain chain = runs_[j].chain;
      if (kind == Chain::timestep && chain == Chain::velocities) continue;
      if (kind == Chain::string && chain != Chain::string) continue;
      return chain == kind;
    }
    return false;
  }

  static std::string flag(bool chained) { return chained ? "0" : "1"; }

  // READ 1004: 16 a card, and a blank card for an empty list.
  static void add_velocity_cards(std::string& deck, const std::vector<std::string>& values) {
    if (values.empty()) add_card(deck, "");
    for (std::size_t k = 0; k < values.size(); k += kVelocitiesPerCard) {
      std::string card;
      for (std::size_t j = k; j < std::min(values.size(), k + kVelocitiesPerCard); ++j)
        card += right_justified(values[j], 5);
      add_card(deck, card);
    }
  }

  const DeckSpec& spec_;
  std::vector<std::string> constants_;
  std::vector<Resolved> runs_;
};

}  // namespace

RunSpec first_run_defaults() {
  RunSpec run;
  run.n = "101";
  run.iten = "1";
  run.dt = ".001";
  run.eps = "0";
  return run;
}

std::string punch_deck(const DeckSpec& spec) {
  try {
    return DeckPuncher(spec).punch();
  } catch (const PunchError& error) {
    if (!error.where().empty()) throw;
    throw PunchError(spec.where, error.what());
  }
}

}  // namespace solwave::tools
