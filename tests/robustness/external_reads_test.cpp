// Every row of tests/robustness/data/external_reads.tsv: records read from
// an external file by gfortran 12 (make_external_reads.py), read again here
// through CardReader and ReadStatement, as a deck is read. Where a byte, a
// sign before blanks or a carriage return makes gfortran read a record
// differently from an internal file (tests/data/fortran_io/input.tsv), this
// table is the rule for decks.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/format.hpp"

namespace solwave::fio {
namespace {

const std::string kTable =
    std::string(SOLWAVE_SOURCE_DIR) + "/tests/robustness/data/external_reads.tsv";

// "\x00" and friends back to bytes.
std::string unescape(const std::string& text) {
  std::string bytes;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 3 < text.size() && text[i + 1] == 'x') {
      bytes += static_cast<char>(std::stoi(text.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      bytes += text[i];
    }
  }
  return bytes;
}

std::string bits(float value) {
  std::uint32_t b;
  std::memcpy(&b, &value, sizeof b);
  return fmt::format("{:08X}", b);
}

// The records read READ after READ until the end, as probe_external.f does.
std::string read_all(char kind, int items, const Format& format, BlankMode blank,
                     const std::string& records) {
  std::istringstream in(records + "\n");
  CardReader cards(in, "table", blank);
  std::string answers;
  for (;;) {
    std::string answer;
    try {
      ReadStatement read(cards, format, "");
      for (int i = 0; i < items; ++i) {
        if (kind == 'I') {
          int value = 0;
          read.get(value, "I");
          answer += (i ? " " : "") + std::to_string(value);
        } else {
          float value = 0;
          read.get(value, "X");
          answer += (i ? " " : "") + bits(value);
        }
      }
      read.end();
    } catch (const DeckError& error) {
      if (error.message().rfind("end of deck", 0) == 0) break;
      answer = "error";
    }
    answers += (answers.empty() ? "" : " | ") + answer;
  }
  return answers;
}

TEST(ExternalReads, EveryRowAsGfortranReadIt) {
  std::ifstream table(kTable, std::ios::binary);
  ASSERT_TRUE(table) << kTable;
  std::string line;
  int rows = 0, failures = 0;
  for (int number = 1; std::getline(table, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream split(line);
    for (std::string cell; std::getline(split, cell, '\t');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 4u) << "external_reads.tsv:" << number;
    ++rows;
    const char kind = cells[0][0];
    const int items = cells[0][1] - '0';
    // "(BN,3I5)": the blank mode is the reader's, the rest the FORMAT.
    const BlankMode blank = cells[1].substr(1, 2) == "BZ" ? BlankMode::zero : BlankMode::null;
    const Format format("(" + cells[1].substr(4));
    const std::string records = unescape(cells[2].substr(1, cells[2].size() - 2));
    const std::string got = read_all(kind, items, format, blank, records);
    if (got != cells[3] && ++failures <= 40)
      ADD_FAILURE() << "external_reads.tsv:" << number << ": " << cells[1] << " " << cells[2]
                    << ": got " << got << ", gfortran " << cells[3];
  }
  EXPECT_GT(rows, 13000);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace solwave::fio
