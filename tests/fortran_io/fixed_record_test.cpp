// The printout's records of FORMAT(10F10.5) built by print_10f10_5, against
// what gfortran and libf2c printed (output.tsv's F10.5 rows), against the
// general path (fmt) field by field on edge values, and against
// PrintStatement for whole statements of every length.
#include "fortran_io/fixed_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fortran_io/edit_output.hpp"
#include "fortran_io/format.hpp"
#include "fortran_io/printer.hpp"
#include "support/required_isa.hpp"
#include "tables.hpp"

namespace solwave::fio {
namespace {

constexpr Dialect kDialects[] = {Dialect::gfortran, Dialect::f2c};

std::string fast_field(float value, Dialect dialect) {
  char out[detail::f10_5_room];
  detail::write_f10_5(out, value, dialect);
  return std::string(out, 10);
}

std::string general_field(float value, Dialect dialect) {
  std::string field;
  detail::edit_f_general(field, static_cast<double>(value), 10, 5, dialect);
  return field;
}

const char* name(Dialect dialect) { return dialect == Dialect::f2c ? "f2c" : "gfortran"; }

// Every F10.5 row the two runtimes printed.
TEST(FixedRecord, FieldMatchesGfortranAndF2c) {
  int rows = 0;
  for (const auto& row : testing::read_table("output.tsv")) {
    if (row.cells[0] != "F10.5") continue;
    ++rows;
    const float value =
        testing::float_from_bits(static_cast<std::uint32_t>(std::stoul(row.cells[1], nullptr, 16)));
    EXPECT_EQ(fast_field(value, Dialect::gfortran), testing::unbracket(row.cells[2]))
        << "output.tsv:" << row.line;
    EXPECT_EQ(fast_field(value, Dialect::f2c), testing::unbracket(row.cells[3]))
        << "output.tsv:" << row.line;
  }
  EXPECT_GT(rows, 500);
}

std::vector<float> edge_values() {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> values = {0.0f,
                               -0.0f,
                               inf,
                               -inf,
                               nan,
                               -nan,
                               std::numeric_limits<float>::max(),
                               std::numeric_limits<float>::lowest(),
                               std::numeric_limits<float>::denorm_min(),
                               -std::numeric_limits<float>::denorm_min(),
                               std::numeric_limits<float>::min(),
                               1e-6f,
                               -1e-6f,
                               4.9e-6f,
                               5e-6f,
                               -5e-6f,
                               5.1e-6f,
                               1e-5f,
                               -1e-5f,
                               0.5f,
                               -0.5f,
                               1.0f,
                               -1.0f,
                               9.99999f,
                               10.0f,
                               99.999995f,
                               999.99999f,
                               -999.99999f,
                               -999.999995f,
                               1000.0f,
                               -1000.0f,
                               9999.99999f,
                               9999.999995f,
                               9999.5f,
                               9998.75f,
                               -999.5f,
                               999.5f,
                               -998.25f,
                               -9999.0f,
                               10000.0f,
                               -10000.0f,
                               16383.999f,
                               16384.0f,
                               -16384.0f,
                               99999.0f,
                               99999.5f,
                               1e5f,
                               -1e5f,
                               1e6f,
                               1e10f,
                               3.14159265f,
                               -2.71828183f};
  // Ties: j / 64 for odd j is the only kind F10.5 has (x * 10^5 = k + 1/2
  // needs 2^6 in x's denominator); both runtimes round them to even.
  for (int j = 1; j < 64 * 20; j += 2) {
    values.push_back(static_cast<float>(j) / 64.0f);
    values.push_back(-static_cast<float>(j) / 64.0f);
  }
  // Both sides of every power of two the field can hold, and of the limits.
  for (int e = -149; e <= 20; ++e) {
    const float p = std::ldexp(1.0f, e);
    for (float v : {p, std::nextafter(p, 0.0f), std::nextafter(p, 2 * p)}) {
      values.push_back(v);
      values.push_back(-v);
    }
  }
  for (float limit : {1e4f, 1e3f, 1e-5f, 5e-6f, 16384.0f}) {
    for (float v = limit, n = 0; n < 8; ++n, v = std::nextafter(v, 0.0f)) values.push_back(v);
    for (float v = limit, n = 0; n < 8; ++n, v = std::nextafter(v, 1e30f)) values.push_back(v);
  }
  return values;
}

TEST(FixedRecord, FieldMatchesGeneralPathOnEdges) {
  for (Dialect dialect : kDialects)
    for (float value : edge_values())
      ASSERT_EQ(fast_field(value, dialect), general_field(value, dialect))
          << name(dialect) << " " << std::hexfloat << value;
}

// Random bit patterns: every exponent and sign, NaNs with payloads.
TEST(FixedRecord, FieldMatchesGeneralPathOnRandomBits) {
  std::mt19937 random(20261215);
  for (int n = 0; n < 400000; ++n) {
    const float value = testing::float_from_bits(static_cast<std::uint32_t>(random()));
    for (Dialect dialect : kDialects)
      ASSERT_EQ(fast_field(value, dialect), general_field(value, dialect))
          << name(dialect) << " " << std::hexfloat << value;
  }
}

// Values of the kind a string's table holds: |y| below 10, many tiny.
TEST(FixedRecord, FieldMatchesGeneralPathOnTableValues) {
  std::mt19937 random(510);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-60, 14);
  for (int n = 0; n < 400000; ++n) {
    const float value = std::ldexp(unit(random), exponent(random));
    for (Dialect dialect : kDialects)
      ASSERT_EQ(fast_field(value, dialect), general_field(value, dialect))
          << name(dialect) << " " << std::hexfloat << value;
  }
}

template <class Real>
std::string by_statement(const std::vector<Real>& values, Dialect dialect) {
  static const Format f2003("(10F10.5)");  // outlives the statement
  Printer printer(dialect);
  PrintStatement statement(printer, f2003);
  for (Real value : values) statement.put(value);
  statement.end();
  return printer.text();
}

template <class Real>
std::string by_records(const std::vector<Real>& values, Dialect dialect) {
  Printer printer(dialect);
  print_10f10_5(printer, values);
  return printer.text();
}

// Whole statements of every length around the record's ten, the empty list
// (one empty record) included, in REAL and DOUBLE PRECISION.
TEST(FixedRecord, RecordsMatchPrintStatement) {
  const std::vector<float> edges = edge_values();
  for (Dialect dialect : kDialects) {
    for (std::size_t n = 0; n <= 35; ++n) {
      std::vector<float> values(edges.begin(), edges.begin() + n);
      std::vector<double> doubles(values.begin(), values.end());
      doubles.insert(doubles.begin(), 0.1);  // not a float's value
      doubles.pop_back();
      ASSERT_EQ(by_records(values, dialect), by_statement(values, dialect))
          << name(dialect) << " n=" << n;
      ASSERT_EQ(by_records(doubles, dialect), by_statement(doubles, dialect))
          << name(dialect) << " n=" << n;
    }
    EXPECT_EQ(by_records(edges, dialect), by_statement(edges, dialect)) << name(dialect);
    std::vector<double> doubles(edges.begin(), edges.end());
    for (double& d : doubles) d = d / 3.0;
    EXPECT_EQ(by_records(doubles, dialect), by_statement(doubles, dialect)) << name(dialect);
  }
  EXPECT_EQ(by_records(std::vector<float>{}, Dialect::gfortran), "\n");
  EXPECT_EQ(by_records(std::vector<float>{-0.0f, 0.5f}, Dialect::gfortran),
            "  -0.00000   0.50000\n");
  EXPECT_EQ(by_records(std::vector<float>{-0.0f, 0.5f}, Dialect::f2c), "    .00000    .50000\n");
}

// What write_f10_5 says of the field: a number exactly when the text holds
// none of the characters of NaN, Infinity or asterisks (what the blow-up
// watch looks for).
bool looks_like_a_number(const std::string& field) {
  return field.find_first_of("*NnIi") == std::string::npos;
}

TEST(FixedRecord, FieldSaysWhetherItPrintedANumber) {
  std::vector<float> values = edge_values();
  std::mt19937 random(1972);
  for (int n = 0; n < 200000; ++n)
    values.push_back(testing::float_from_bits(static_cast<std::uint32_t>(random())));
  for (Dialect dialect : kDialects) {
    for (float value : values) {
      char out[detail::f10_5_room];
      const bool number = detail::write_f10_5(out, value, dialect);
      ASSERT_EQ(number, looks_like_a_number(std::string(out, 10)))
          << name(dialect) << " " << std::hexfloat << value << " [" << std::string(out, 10) << "]";
    }
  }
}

// Checks write_f10_5_fields by path on the values in groups of every count
// up to a record's ten, against the general path field by field, and its
// number flag; the columns past the group's must be left as they were.
void check_fields(const std::vector<float>& values, Dialect dialect, detail::FieldPath path) {
  for (std::size_t at = 0; at < values.size(); at += 10) {
    for (std::size_t count :
         {std::size_t{10}, std::size_t{8}, std::size_t{9}, std::size_t{3}, std::size_t{1}}) {
      count = std::min(count, values.size() - at);
      char out[10 * 10 + detail::f10_5_room];
      std::memset(out, '#', sizeof out);
      const std::span<const float> group(values.data() + at, count);
      const bool numbers = detail::write_f10_5_fields(out, group, dialect, path);
      bool all = true;
      for (std::size_t k = 0; k < count; ++k) {
        const std::string field(out + 10 * k, 10);
        ASSERT_EQ(field, general_field(group[k], dialect))
            << name(dialect) << " " << std::hexfloat << group[k] << " field " << k << " of "
            << count << " path " << static_cast<int>(path);
        all &= looks_like_a_number(field);
      }
      ASSERT_EQ(numbers, all) << name(dialect) << " at " << at << " count " << count << " path "
                              << static_cast<int>(path);
      // The vector paths write exactly the group's columns (the scalar one
      // may clobber past them, within the room).
      if (path != detail::FieldPath::scalar && numbers) {
        ASSERT_EQ(out[10 * count], '#') << "count " << count << " path " << static_cast<int>(path);
      }
    }
  }
}

// write_f10_5_fields by one path, against the general path.
void check_fields_by(detail::FieldPath path) {
  std::mt19937 random(8);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<float> table, bits, mixed;
  for (int n = 0; n < 200000; ++n) {
    table.push_back(std::ldexp(unit(random), static_cast<int>(random() % 75) - 60));
    bits.push_back(testing::float_from_bits(static_cast<std::uint32_t>(random())));
  }
  // Mostly a table's values, now and then one of the edges (NaN, Infinity,
  // asterisks, signed zeros, ties) among them, in every lane.
  const std::vector<float> edges = edge_values();
  mixed = table;
  for (std::size_t i = 0; i < mixed.size(); i += 1 + random() % 23)
    mixed[i] = edges[random() % edges.size()];
  for (Dialect dialect : kDialects) {
    check_fields(edges, dialect, path);
    check_fields(table, dialect, path);
    check_fields(bits, dialect, path);
    check_fields(mixed, dialect, path);
  }
}

// Each path is its own test: one the processor lacks is skipped, saying so
// (a failure where SOLWAVE_REQUIRE_ISA names it).
TEST(FixedRecord, FieldsAtOnceMatchGeneralPathScalar) {
  check_fields_by(detail::FieldPath::scalar);
}

TEST(FixedRecord, FieldsAtOnceMatchGeneralPathAvx2) {
  SOLWAVE_SKIP_WITHOUT_ISA("avx2", detail::field_path_available(detail::FieldPath::avx2));
  check_fields_by(detail::FieldPath::avx2);
}

TEST(FixedRecord, FieldsAtOnceMatchGeneralPathAvx512) {
  SOLWAVE_SKIP_WITHOUT_ISA("avx512", detail::field_path_available(detail::FieldPath::avx512));
  check_fields_by(detail::FieldPath::avx512);
}

// Through a FILE, in blocks: the records formatted in the printer's block
// are the bytes of those kept without one, across many blocks, with
// records of other statements and a record longer than a block between.
TEST(FixedRecord, RecordsInTheBlockOfAFile) {
  std::vector<float> values(301);
  std::mt19937 random(31);
  std::uniform_real_distribution<float> unit(-20.0f, 20.0f);
  for (bool background : {false, true}) {
    Printer kept(Dialect::f2c);
    std::FILE* file = std::tmpfile();
    ASSERT_NE(file, nullptr);
    {
      Printer printer(Dialect::f2c, file, background);
      for (int k = 0; k < 600; ++k) {
        for (float& v : values) v = unit(random);
        const std::string head =
            k == 300 ? std::string(200000, 'x') : " TIMESTEP=" + std::to_string(k);
        printer.write_record(head);
        kept.write_record(head);
        print_10f10_5(printer, values);
        print_10f10_5(kept, values);
      }
      printer.flush();
    }
    std::rewind(file);
    std::string text;
    char chunk[65536];
    for (std::size_t got; (got = std::fread(chunk, 1, sizeof chunk, file)) > 0;)
      text.append(chunk, got);
    std::fclose(file);
    ASSERT_GT(kept.text().size(), 20u << 16);
    EXPECT_TRUE(text == kept.text()) << "background " << background;
  }
}

}  // namespace
}  // namespace solwave::fio
