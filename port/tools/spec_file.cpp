// A punch spec file, YAML (JSON being YAML's flow style, a JSON file reads
// too). yaml-cpp keeps every scalar as its text, so "dt: .001" is punched as
// the decimal .001, never through a double:
//
//   mass: .01          # READ 1003; these five default to section 3's
//   dx: .02
//   n: 101             # run values here are the first run's defaults
//   runs:
//     - eps: .02       # the first run
//       kmax: 350
//       iprint: 50
//       left: [40, 40, 40, 40, 40]
//     - eps: 0         # a run names what changes; chain: timestep inferred
//       chain: timestep
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <map>
#include <sstream>
#include <vector>

#include "fortran_io/deck_error.hpp"
#include "tools/punch.hpp"

namespace solwave::tools {

namespace {

std::string at(const std::string& name, const YAML::Mark& mark) {
  return mark.line >= 0 ? fmt::format("{}:{}", name, mark.line + 1) : name;
}

// The most velocities a spec may give in all: as many as a spec of 1 MiB
// (read_spec's callers refuse a longer one) holds written out ("0," each), so
// that only aliases meet the bound; it bounds the deck at 131,072 cards.
constexpr std::size_t kMaxVelocities = 1u << 19;

class SpecReader {
 public:
  explicit SpecReader(const std::string& name) : name_(name) {}

  DeckSpec read(const YAML::Node& root) {
    DeckSpec spec;
    spec.where = at(name_, root.Mark());
    if (!root.IsMap()) fail(root, "a punch spec is a map of names to values (YAML or JSON)");
    RunSpec defaults;
    defaults.where = spec.where;
    bool has_run_values = false;
    std::map<std::string, int> seen;  // key -> its line, for duplicates
    YAML::Node runs;
    bool has_runs = false;
    for (const auto& entry : root) {
      const std::string key = key_of(entry.first, seen);
      const YAML::Node& value = entry.second;
      const std::string where = at(name_, entry.first.Mark());
      if (key == "mass") spec.mass = scalar(value, key);
      else if (key == "g") spec.g = scalar(value, key);
      else if (key == "alpha") spec.alpha = scalar(value, key);
      else if (key == "dx") spec.dx = scalar(value, key);
      else if (key == "t0") spec.t0 = scalar(value, key);
      else if (key == "runs") {
        runs = value;
        has_runs = true;
        continue;
      } else if (run_value(defaults, key, value, entry.first)) {
        has_run_values = true;
        defaults.where_of[key] = where;
        continue;
      }
      spec.where_of[key] = where;
    }
    if (has_runs) {
      if (!runs.IsSequence() || runs.size() == 0)
        fail(runs, "runs is a list of runs, each a map of values");
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const YAML::Node run_node = runs[i];
        if (!run_node.IsMap()) fail(run_node, "each run is a map of values");
        RunSpec run = i == 0 ? defaults : RunSpec{};
        run.where = at(name_, run_node.Mark());
        std::map<std::string, int> run_seen;
        for (const auto& entry : run_node) {
          const std::string key = key_of(entry.first, run_seen);
          run_value(run, key, entry.second, entry.first, true);
          run.where_of[key] = at(name_, entry.first.Mark());
        }
        spec.runs.push_back(std::move(run));
      }
    } else if (has_run_values) {
      spec.runs.push_back(defaults);
    } else {
      fail(root, "no run: give runs, or the run's values (kmax, iprint, ...) at the top");
    }
    return spec;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw PunchError(at(name_, node.Mark()), message);
  }

  // A key, once in its map: YAML forbids a key twice, and yaml-cpp would
  // keep both, the first for root["key"] and the last for a loop.
  std::string key_of(const YAML::Node& node, std::map<std::string, int>& seen) const {
    if (!node.IsScalar()) fail(node, "a name is text, e.g. kmax");
    const std::string key = node.Scalar();
    const auto [found, inserted] = seen.emplace(key, node.Mark().line + 1);
    if (!inserted)
      fail(node, fmt::format("\"{}\" is given twice, here and on line {}: give it once",
                             fio::printable(key), found->second));
    return key;
  }

  std::string scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, fmt::format("{} takes one number", key));
    return node.Scalar();
  }

  std::vector<std::string> list(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence())
      fail(node, fmt::format("{} takes a list of velocities, e.g. [60, 50, 40]", key));
    // An alias (*name) repeats a list without its text: the velocities are
    // counted as expanded, before they are copied.
    velocities_ += node.size();
    if (velocities_ > kMaxVelocities)
      fail(node, fmt::format("more than {} velocities in all, counting each alias (*name) as "
                             "the values it repeats: a spec of 1 MiB written out holds no more",
                             kMaxVelocities));
    std::vector<std::string> values;
    values.reserve(node.size());
    for (const auto& item : node) values.push_back(scalar(item, key));
    return values;
  }

  // One value of a run; false for a key that is none (at the top level,
  // where the caller knows the other keys), an error inside a run.
  bool run_value(RunSpec& run, const std::string& key, const YAML::Node& value,
                 const YAML::Node& key_node, bool in_run = false) const {
    static const std::map<std::string, std::optional<std::string> RunSpec::*> numbers{
        {"n", &RunSpec::n},     {"iten", &RunSpec::iten}, {"dt", &RunSpec::dt},
        {"eps", &RunSpec::eps}, {"kmax", &RunSpec::kmax}, {"iprint", &RunSpec::iprint},
        {"jv", &RunSpec::jv},   {"jv2", &RunSpec::jv2}};
    if (auto found = numbers.find(key); found != numbers.end()) {
      run.*(found->second) = scalar(value, key);
    } else if (key == "left") {
      run.left = list(value, key);
    } else if (key == "right") {
      run.right = list(value, key);
    } else if (key == "chain") {
      const std::string chain = scalar(value, key);
      if (chain == "velocities") run.chain = Chain::velocities;
      else if (chain == "timestep") run.chain = Chain::timestep;
      else if (chain == "string") run.chain = Chain::string;
      else
        fail(value, fmt::format("chain is velocities, timestep or string, not \"{}\"",
                                fio::printable(chain)));
    } else {
      fail(key_node,
           fmt::format("unknown name \"{}\": a {} names {}", fio::printable(key),
                       in_run ? "run" : "spec",
                       in_run ? "n, iten, dt, eps, kmax, iprint, left, right, jv, jv2, chain"
                              : "mass, g, alpha, dx, t0, runs, or a run's values"));
    }
    return true;
  }

  const std::string& name_;
  mutable std::size_t velocities_ = 0;  // in every left and right list so far
};

// Where each document of a YAML stream starts; nothing else is kept.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> starts;
};

}  // namespace

DeckSpec read_spec(const std::string& text, const std::string& name) {
  const auto place = [&](const YAML::Mark& mark) {
    return mark.line >= 0 ? fmt::format("{}:{}", name, mark.line + 1) : name;
  };
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // A second document: at most two are parsed (YAML::LoadAll can loop
    // for ever on some damaged streams).
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts documents;
    if (parser.HandleNextDocument(documents) && parser.HandleNextDocument(documents) &&
        documents.starts.size() > 1)
      throw PunchError(place(documents.starts[1]),
                       "a second YAML document: a punch spec is one document; put its runs "
                       "under runs of the first");
  } catch (const YAML::Exception& error) {
    throw PunchError(place(error.mark), "not YAML or JSON: " + fio::printable(error.msg));
  }
  try {
    return SpecReader(name).read(root);
  } catch (const YAML::Exception& error) {  // a conversion yaml-cpp refuses
    throw PunchError(place(error.mark), "not a punch spec: " + fio::printable(error.msg));
  }
}

}  // namespace solwave::tools
