// What the analysis tests share: files of the source tree, and the series
// of a deck (run through the core) or of a golden printout.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "analysis/series.hpp"
#include "support/files.hpp"

namespace solwave::analysis::test {

inline const std::string kSource = SOLWAVE_SOURCE_DIR;

using solwave::test::read_file;

inline std::string deck_path(const std::string& name) {
  return kSource + "/decks/" + name + ".deck";
}
inline std::string golden_path(const std::string& dialect, const std::string& name) {
  return kSource + "/golden/" + dialect + "/" + name + ".out";
}

inline Series deck_series(const std::string& name) {
  std::ostringstream warnings;
  return read_series(read_file(deck_path(name)), name + ".deck", warnings);
}
inline Series golden_series(const std::string& dialect, const std::string& name) {
  std::ostringstream warnings;
  return read_series(read_file(golden_path(dialect, name)), name + ".out", warnings);
}

}  // namespace solwave::analysis::test
