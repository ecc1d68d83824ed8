// Reading the measured tables of tests/data/fortran_io: tab-separated
// rows, '#' starts a comment line, texts in [brackets] so that their
// blanks show.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace solwave::fio::testing {

inline std::string data_path(const std::string& name) {
  return std::string(SOLWAVE_SOURCE_DIR) + "/tests/data/fortran_io/" + name;
}

inline std::string read_file(const std::string& name) {
  std::ifstream in(data_path(name), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Row {
  int line;
  std::vector<std::string> cells;
};

inline std::vector<Row> read_table(const std::string& name) {
  std::ifstream in(data_path(name));
  std::vector<Row> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    Row row{number, {}};
    std::size_t start = 0;
    for (;;) {
      std::size_t tab = line.find('\t', start);
      row.cells.push_back(line.substr(start, tab - start));
      if (tab == std::string::npos) break;
      start = tab + 1;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// "[  0.5]" -> "  0.5"
inline std::string unbracket(const std::string& cell) { return cell.substr(1, cell.size() - 2); }

inline float float_from_bits(std::uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
inline std::uint32_t bits_of(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
inline std::uint64_t bits_of(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace solwave::fio::testing
