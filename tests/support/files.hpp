// Files the tests read: a whole file as bytes, and the decks of decks/.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace solwave::test {

// The bytes of PATH; throws when it cannot be opened, so that a missing
// file fails the test that wanted it rather than reading as empty.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The names of decks/*.deck (without .deck) under SOURCE, sorted.
inline std::vector<std::string> deck_names(const std::string& source) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(source + "/decks"))
    if (entry.path().extension() == ".deck") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace solwave::test
