// F10.5 of a REAL for the printout's table (fixed_record.hpp), by one
// rounding in double precision and tables of the field's text.
//
// A finite REAL below 2^14 in magnitude has a significand of at most 24
// bits; times 10^5 (3125 * 2^5, 12 significant bits) it has at most 36, so
// that double(|item|) * 10^5 is exact, and below 2^14 * 10^5 < 2^31.
// Adding 2^52 rounds it to an integer (the low bits of the sum), to
// nearest, ties to even: the rule of exact_fixed.hpp and of both runtimes
// (the program never changes the rounding mode). That integer n holds the
// field's digits: the integer part n / 10^5 and the five decimals.
//
// The text: columns 1-4 the integer part, right-justified, with the sign
// before it (heads below), column 5 the point, 6-10 the decimals:
//   - an integer part of 5 digits, or of 4 with a '-', does not fit:
//     ten asterisks (X3.9-1978 13.5.9);
//   - an integer part of zero: gfortran prints the optional "0" (the field
//     always has room for it here), libf2c never does;
//   - a negative item printed as zero: gfortran keeps its '-', libf2c
//     drops it.
// NaN, Infinity and |item| >= 2^14 (which prints asterisks, as 2^14 has
// five digits before the point) are spelled as the general write_f spells
// them, from a table of their texts.
#include "fixed_record.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "edit_output.hpp"

namespace solwave::fio {

namespace detail {

namespace {
constexpr int kWidth = 10;  // F10.5
constexpr int kDigits = 5;
constexpr int kFields = 10;  // 10F10.5
static_assert(f10_5_room >= write_f_room);

// Four columns as a little-endian word: column 1 in the lowest byte.
constexpr std::uint32_t columns4(const char (&c)[4]) {
  return std::uint32_t(static_cast<unsigned char>(c[0])) |
         std::uint32_t(static_cast<unsigned char>(c[1])) << 8 |
         std::uint32_t(static_cast<unsigned char>(c[2])) << 16 |
         std::uint32_t(static_cast<unsigned char>(c[3])) << 24;
}

struct FieldTables {
  // Columns 1-4 for an integer part 0-9999: heads[2 * f2c + sign][integer].
  // With the sign, the entries from 1000 up are never used (asterisks).
  std::uint32_t heads[4][10000];
  std::uint16_t pairs[100];     // "00" to "99"
  std::uint32_t triples[1000];  // "000" to "999", a fourth byte 0
};

constexpr FieldTables make_field_tables() {
  FieldTables t{};
  for (int table = 0; table < 4; ++table) {
    const bool f2c = table >= 2, sign = (table & 1) != 0;
    for (int integer = 0; integer < 10000; ++integer) {
      char c[4] = {' ', ' ', ' ', ' '};
      int at = 3;
      // libf2c prints no digit before the point for a zero integer part.
      if (integer != 0 || !f2c) {
        for (int rest = integer; at >= 0; rest /= 10) {
          c[at--] = static_cast<char>('0' + rest % 10);
          if (rest < 10) break;
        }
      }
      if (sign && at >= 0) c[at] = '-';
      t.heads[table][integer] = columns4(c);
    }
  }
  for (int i = 0; i < 100; ++i)
    t.pairs[i] = static_cast<std::uint16_t>(('0' + i / 10) | ('0' + i % 10) << 8);
  for (int i = 0; i < 1000; ++i)
    t.triples[i] = std::uint32_t('0' + i / 100) | std::uint32_t('0' + i / 10 % 10) << 8 |
                   std::uint32_t('0' + i % 10) << 16;
  return t;
}

constexpr FieldTables field_tables = make_field_tables();

constexpr std::uint32_t kMagnitude = 0x7fffffffu;
constexpr std::uint32_t kTwoTo14 = 0x46800000u;  // the bits of 2^14
constexpr std::uint32_t kInfinity = 0x7f800000u;

// What write_f prints for NaN, Infinity and |item| >= 2^14 in F10.5
// (edit_output.cpp), each padded to 16 bytes so that one copy writes it:
// [kind][2 * f2c + negative], kind 0 NaN, 1 Infinity, 2 asterisks.
struct WideText {
  char text[16];
};
constexpr WideText kWide[3][4] = {{{"       NaN"}, {"       NaN"}, {"       nan"}, {"      -nan"}},
                                  {{"  Infinity"}, {" -Infinity"}, {"       inf"}, {"      -inf"}},
                                  {{"**********"}, {"**********"}, {"**********"}, {"**********"}}};
constexpr std::string_view kStars = "**********";
static_assert(f10_5_room >= sizeof(WideText));

// The field of an item that is not finite or not below 2^14.
[[gnu::always_inline]] inline void write_wide(char* out, std::uint32_t bits, Dialect dialect) {
  const std::uint32_t magnitude = bits & kMagnitude;
  const unsigned kind = magnitude > kInfinity ? 0 : magnitude == kInfinity ? 1 : 2;
  const unsigned spelling = 2 * (dialect == Dialect::f2c) + (bits >> 31);
  std::memcpy(out, kWide[kind][spelling].text, sizeof(WideText));
}
}  // namespace

namespace {
// Columns 1-10 of a field from the indexes of its head (heads[2 * f2c +
// sign][integer] as one flat table: 10000 * (2 * f2c + sign) + integer),
// decimal pair and decimal triple in field_tables; columns 1-8 as one word
// (column 1 its lowest byte), then 9-10.
[[gnu::always_inline]] inline void put_columns(char* out, std::uint32_t head, std::uint32_t high,
                                               std::uint32_t low) {
  const std::uint32_t triple = field_tables.triples[low];
  std::uint64_t word = (&field_tables.heads[0][0])[head] | std::uint64_t{'.'} << 32 |
                       std::uint64_t{field_tables.pairs[high]} << 40 | std::uint64_t{triple} << 56;
  if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
  std::memcpy(out, &word, 8);
  const std::uint16_t tail = static_cast<std::uint16_t>(
      std::endian::native == std::endian::little ? triple >> 8 : __builtin_bswap16(triple >> 8));
  std::memcpy(out + 8, &tail, 2);
}

// write_f10_5, inlined into the records' loop.
[[gnu::always_inline]] inline bool f10_5(char* out, float value, Dialect dialect) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
  const std::uint32_t magnitude = bits & kMagnitude;
  if (magnitude >= kTwoTo14) [[unlikely]] {
    write_wide(out, bits, dialect);
    return false;
  }
  const double scaled = static_cast<double>(std::bit_cast<float>(magnitude)) * 1e5 + 0x1p52;
  const std::uint32_t n = static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(scaled));
  const std::uint32_t integer = n / 100000;  // < 16384
  const std::uint32_t decimals = n - integer * 100000;
  const std::uint32_t f2c = dialect == Dialect::f2c;
  const std::uint32_t sign = (bits >> 31) & (n != 0 || !f2c);
  if (integer >= 10000 - 9000 * sign) [[unlikely]] {  // 5 digits, or 4 and a '-'
    std::memcpy(out, kStars.data(), kWidth);
    return false;
  }
  const std::uint32_t high = decimals / 1000, low = decimals - high * 1000;
  put_columns(out, (2 * f2c + sign) * 10000 + integer, high, low);
  return true;
}
}  // namespace

bool write_f10_5(char* out, float value, Dialect dialect) { return f10_5(out, value, dialect); }

namespace {

#if defined(__x86_64__) && defined(__GNUC__)
#define SOLWAVE_F10_5_AVX2 1
// Eight fields at once: the scaling, the rounding and the split into the
// integer part, the first two decimals and the last three in 256-bit
// vectors, in double precision, every step exact:
//   t = (|x| * 10^5 + 2^52) - 2^52          the integer n, as f10_5 has it;
//   I = floor((t + 1/2) * 10^-5)            n / 10^5: (t + 1/2) / 10^5 lies
//                                           at least 5e-6 from an integer,
//                                           far more than the product's
//                                           rounding error (below 4e-12);
//   D = t - I * 10^5, H = floor((D + 1/2) * 10^-3), L = D - H * 10^3.
// The sign, the asterisks' test and the head's index in 32-bit lanes; the
// text then from the tables, field by field. A group holding a value
// f10_5 does not print as a number goes to f10_5 whole. Returns false for
// such a group (true: all numbers), having written it.
//
// count (1 to 8) fields: a shorter group, the last two of a record of ten,
// is loaded with a mask (the lanes past it read nothing and are zero), so
// that no field of the table goes the scalar way.
[[gnu::target("avx2")]] bool eight_fields_avx2(char* out, const float* values, int count,
                                               Dialect dialect) {
  const __m256i lanes =
      _mm256_cmpgt_epi32(_mm256_set1_epi32(count), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  const __m256i bits = count == 8
                           ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(values))
                           : _mm256_maskload_epi32(reinterpret_cast<const int*>(values), lanes);
  const __m256i magnitude = _mm256_and_si256(bits, _mm256_set1_epi32(kMagnitude));
  // |x| >= 2^14, Infinity, NaN (as integers: the bits are below 2^31).
  const __m256i wide =
      _mm256_cmpgt_epi32(magnitude, _mm256_set1_epi32(static_cast<int>(kTwoTo14 - 1)));
  std::uint32_t fallback = static_cast<std::uint32_t>(_mm256_movemask_epi8(wide));
  alignas(32) std::int32_t head[8], high[8], low[8];
  if (fallback == 0) {
    const __m256 absolute = _mm256_castsi256_ps(magnitude);
    const __m256d scale = _mm256_set1_pd(1e5), round = _mm256_set1_pd(0x1p52),
                  half = _mm256_set1_pd(0.5), tenth5 = _mm256_set1_pd(1e-5),
                  thousand = _mm256_set1_pd(1e3), tenth3 = _mm256_set1_pd(1e-3);
    __m128i integer4[2], high4[2], low4[2];
    for (int part = 0; part < 2; ++part) {
      const __m128 four =
          part == 0 ? _mm256_castps256_ps128(absolute) : _mm256_extractf128_ps(absolute, 1);
      const __m256d scaled = _mm256_mul_pd(_mm256_cvtps_pd(four), scale);
      const __m256d t = _mm256_sub_pd(_mm256_add_pd(scaled, round), round);
      const __m256d i = _mm256_floor_pd(_mm256_mul_pd(_mm256_add_pd(t, half), tenth5));
      const __m256d d = _mm256_sub_pd(t, _mm256_mul_pd(i, scale));
      const __m256d h = _mm256_floor_pd(_mm256_mul_pd(_mm256_add_pd(d, half), tenth3));
      const __m256d l = _mm256_sub_pd(d, _mm256_mul_pd(h, thousand));
      integer4[part] = _mm256_cvttpd_epi32(i);
      high4[part] = _mm256_cvttpd_epi32(h);
      low4[part] = _mm256_cvttpd_epi32(l);
    }
    const __m256i integer = _mm256_setr_m128i(integer4[0], integer4[1]);
    const __m256i high8 = _mm256_setr_m128i(high4[0], high4[1]);
    const __m256i low8 = _mm256_setr_m128i(low4[0], low4[1]);
    // The '-' shows unless libf2c prints the item as zero (n = 0).
    const __m256i zero = _mm256_cmpeq_epi32(_mm256_or_si256(integer, _mm256_or_si256(high8, low8)),
                                            _mm256_setzero_si256());
    const __m256i negative = _mm256_srli_epi32(bits, 31);
    const __m256i sign = dialect == Dialect::f2c ? _mm256_andnot_si256(zero, negative) : negative;
    // Asterisks: 5 digits, or 4 and a '-' (integer > 9999 - 9000 * sign).
    const __m256i limit = _mm256_sub_epi32(_mm256_set1_epi32(9999),
                                           _mm256_mullo_epi32(sign, _mm256_set1_epi32(9000)));
    fallback = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpgt_epi32(integer, limit)));
    // heads[2 * f2c + sign][integer] of the flat table.
    const __m256i index = _mm256_add_epi32(
        integer, _mm256_mullo_epi32(_mm256_add_epi32(sign, _mm256_set1_epi32(
                                                               dialect == Dialect::f2c ? 2 : 0)),
                                    _mm256_set1_epi32(10000)));
    _mm256_store_si256(reinterpret_cast<__m256i*>(head), index);
    _mm256_store_si256(reinterpret_cast<__m256i*>(high), high8);
    _mm256_store_si256(reinterpret_cast<__m256i*>(low), low8);
  }
  if (fallback != 0) [[unlikely]] {
    bool numbers = true;
    for (int k = 0; k < count; ++k) numbers &= f10_5(out + kWidth * k, values[k], dialect);
    return numbers;
  }
  for (int k = 0; k < count; ++k)
    put_columns(out + kWidth * k, static_cast<std::uint32_t>(head[k]),
                static_cast<std::uint32_t>(high[k]), static_cast<std::uint32_t>(low[k]));
  return true;
}

bool has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2") != 0;
  return has;
}

// The bytes of a group of up to sixteen fields, as the AVX-512 path
// assembles them: output byte p is column p % 10 of field k = p / 10, and
// comes from one of three vectors of sixteen 32-bit lanes, lane k of each
// holding that field's columns 1-4 (the head), 5-8 ('.' and the first
// three decimals) and, in its two low bytes, 9-10. For each 64 bytes of
// output ("chunk"): the index of each byte in the head and the middle
// columns taken as one table of 128 bytes, and which bytes are the last
// two columns instead, with their index in that vector.
struct SixteenFieldLayout {
  std::uint8_t pair_index[3][64];  // head bytes 0-63, middle 64-127
  std::uint8_t tail_index[3][64];
  std::uint64_t tail_bytes[3];  // bit b: byte b of the chunk is a column 9 or 10
};

constexpr SixteenFieldLayout make_sixteen_field_layout() {
  SixteenFieldLayout layout{};
  for (int chunk = 0; chunk < 3; ++chunk) {
    for (int b = 0; b < 64; ++b) {
      const int p = 64 * chunk + b, field = p / kWidth, column = p % kWidth;
      if (field >= 16) continue;  // past the sixteenth field: never stored
      if (column < 4) {
        layout.pair_index[chunk][b] = static_cast<std::uint8_t>(4 * field + column);
      } else if (column < 8) {
        layout.pair_index[chunk][b] = static_cast<std::uint8_t>(64 + 4 * field + column - 4);
      } else {
        layout.tail_index[chunk][b] = static_cast<std::uint8_t>(4 * field + column - 8);
        layout.tail_bytes[chunk] |= std::uint64_t{1} << b;
      }
    }
  }
  return layout;
}

constexpr SixteenFieldLayout sixteen_field_layout = make_sixteen_field_layout();

#define SOLWAVE_AVX512_TARGET gnu::target("avx512f,avx512bw,avx512vbmi")
// GCC 12's AVX-512 headers start some results from _mm512_undefined and
// then warn that they may be used uninitialized (they are all written).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// Eight of sixteen lanes of the arithmetic of eight_fields_avx2.
struct Split16 {
  __m256i integer, high, low;
};
[[SOLWAVE_AVX512_TARGET, gnu::always_inline]] inline Split16 split16(__m256 eight) {
  const __m512d scale = _mm512_set1_pd(1e5), round = _mm512_set1_pd(0x1p52),
                half = _mm512_set1_pd(0.5), tenth5 = _mm512_set1_pd(1e-5),
                thousand = _mm512_set1_pd(1e3), tenth3 = _mm512_set1_pd(1e-3);
  constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
  const __m512d scaled = _mm512_mul_pd(_mm512_cvtps_pd(eight), scale);
  const __m512d t = _mm512_sub_pd(_mm512_add_pd(scaled, round), round);
  const __m512d i = _mm512_roundscale_pd(_mm512_mul_pd(_mm512_add_pd(t, half), tenth5), kFloor);
  const __m512d d = _mm512_sub_pd(t, _mm512_mul_pd(i, scale));
  const __m512d h = _mm512_roundscale_pd(_mm512_mul_pd(_mm512_add_pd(d, half), tenth3), kFloor);
  const __m512d l = _mm512_sub_pd(d, _mm512_mul_pd(h, thousand));
  return Split16{_mm512_cvttpd_epi32(i), _mm512_cvttpd_epi32(h), _mm512_cvttpd_epi32(l)};
}
[[SOLWAVE_AVX512_TARGET, gnu::always_inline]] inline __m512i join16(__m256i low, __m256i high) {
  return _mm512_inserti64x4(_mm512_castsi256_si512(low), high, 1);
}
[[SOLWAVE_AVX512_TARGET, gnu::always_inline]] inline __m512i times(__m512i x, int k) {
  return _mm512_mullo_epi32(x, _mm512_set1_epi32(k));
}

// Up to sixteen fields at once, the text too in 512-bit vectors: the
// arithmetic of eight_fields_avx2 (the same exact steps, sixteen lanes);
// the digits by multiplying by reciprocals (for the decimals' pairs and
// triples, below 1000: x / 10 = (x * 205) >> 11, x / 100 = (x * 41) >> 12;
// for the integer part, below 10^4: x / 10 = (x * 6554) >> 16, x / 100 =
// (x * 5243) >> 19, x / 1000 = (x * 8389) >> 23, each exact on its range,
// which the exhaustive check of every float meets whole); then the columns
// put in their places by byte permutations (AVX-512 VBMI) and stored with a
// mask, so that exactly the count fields' columns are written. A group holding a value f10_5 does not print as a
// number goes to f10_5 whole, as in eight_fields_avx2.
[[SOLWAVE_AVX512_TARGET]] bool sixteen_fields_avx512(char* out, const float* values, int count,
                                                     Dialect dialect) {
  const __mmask16 lanes = static_cast<__mmask16>((1u << count) - 1);  // count 1 to 16
  const __m512i bits = _mm512_maskz_loadu_epi32(lanes, values);
  const __m512i magnitude = _mm512_and_si512(bits, _mm512_set1_epi32(kMagnitude));
  __mmask16 fallback =
      _mm512_cmpgt_epi32_mask(magnitude, _mm512_set1_epi32(static_cast<int>(kTwoTo14 - 1)));
  if (fallback == 0) {
    const __m512 absolute = _mm512_castsi512_ps(magnitude);
    const Split16 first = split16(_mm512_castps512_ps256(absolute));
    const Split16 second =
        split16(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(absolute), 1)));
    const __m512i integer = join16(first.integer, second.integer);
    const __m512i high = join16(first.high, second.high);
    const __m512i low = join16(first.low, second.low);
    // The '-' shows unless libf2c prints the item as zero (n = 0).
    const __mmask16 zero =
        _mm512_cmpeq_epi32_mask(_mm512_or_si512(integer, _mm512_or_si512(high, low)),
                                _mm512_setzero_si512());
    const __mmask16 negative = _mm512_cmplt_epi32_mask(bits, _mm512_setzero_si512());
    const bool f2c = dialect == Dialect::f2c;
    const __mmask16 sign = f2c ? static_cast<__mmask16>(negative & ~zero) : negative;
    // Asterisks: 5 digits, or 4 and a '-'.
    const __m512i limit =
        _mm512_mask_blend_epi32(sign, _mm512_set1_epi32(9999), _mm512_set1_epi32(999));
    fallback = _mm512_cmpgt_epi32_mask(integer, limit);
    if (fallback == 0) {
      // Columns 1-4: the integer part's four digits, the leading ones
      // blank (all four for libf2c's zero), the '-' in the last of those.
      const __m512i thousands = _mm512_srli_epi32(times(integer, 8389), 23);
      const __m512i hundreds = _mm512_srli_epi32(times(integer, 5243), 19);  // I / 100
      const __m512i tens = _mm512_srli_epi32(times(integer, 6554), 16);      // I / 10
      const __m512i digits = _mm512_add_epi32(
          _mm512_set1_epi32(0x30303030),
          _mm512_or_si512(
              _mm512_or_si512(thousands,
                              _mm512_slli_epi32(_mm512_sub_epi32(hundreds, times(thousands, 10)),
                                                8)),
              _mm512_or_si512(_mm512_slli_epi32(_mm512_sub_epi32(tens, times(hundreds, 10)), 16),
                              _mm512_slli_epi32(_mm512_sub_epi32(integer, times(tens, 10)), 24))));
      // The blank columns before the first digit, 0 to 4.
      __m512i lead = _mm512_setzero_si512();
      const __m512i one = _mm512_set1_epi32(1);
      for (int power : {1000, 100, 10})
        lead =
            _mm512_mask_add_epi32(lead, _mm512_cmplt_epi32_mask(integer, _mm512_set1_epi32(power)),
                                  lead, one);
      if (f2c)
        lead = _mm512_mask_add_epi32(lead, _mm512_cmpeq_epi32_mask(integer, _mm512_setzero_si512()),
                                     lead, one);
      const __m512i lead_bits = _mm512_slli_epi32(lead, 3);
      // vpsllvd shifts a count of 32 to zero: all four columns blank.
      const __m512i kept = _mm512_sllv_epi32(_mm512_set1_epi32(-1), lead_bits);
      const __m512i blanked =
          _mm512_or_si512(_mm512_and_si512(digits, kept),
                          _mm512_andnot_si512(kept, _mm512_set1_epi32(0x20202020)));
      // ' ' + 13 is '-', in the column before the first digit.
      const __m512i head =
          _mm512_mask_add_epi32(blanked, sign, blanked,
                                _mm512_sllv_epi32(_mm512_set1_epi32(0x0d),
                                                  _mm512_sub_epi32(lead_bits,
                                                                   _mm512_set1_epi32(8))));
      // The decimals' digits d1 d2 (high) and d3 d4 d5 (low).
      const __m512i d1 = _mm512_srli_epi32(_mm512_mullo_epi32(high, _mm512_set1_epi32(205)), 11);
      const __m512i d2 = _mm512_sub_epi32(high, _mm512_mullo_epi32(d1, _mm512_set1_epi32(10)));
      const __m512i d3 = _mm512_srli_epi32(_mm512_mullo_epi32(low, _mm512_set1_epi32(41)), 12);
      const __m512i rest = _mm512_sub_epi32(low, _mm512_mullo_epi32(d3, _mm512_set1_epi32(100)));
      const __m512i d4 = _mm512_srli_epi32(_mm512_mullo_epi32(rest, _mm512_set1_epi32(205)), 11);
      const __m512i d5 = _mm512_sub_epi32(rest, _mm512_mullo_epi32(d4, _mm512_set1_epi32(10)));
      // Columns 5-8, ".ddd", and 9-10, "dd", column 5 or 9 the lowest byte.
      const __m512i middle =
          _mm512_add_epi32(_mm512_set1_epi32(0x3030302e),
                           _mm512_or_si512(_mm512_slli_epi32(d1, 8),
                                           _mm512_or_si512(_mm512_slli_epi32(d2, 16),
                                                           _mm512_slli_epi32(d3, 24))));
      const __m512i tail = _mm512_add_epi32(_mm512_set1_epi32(0x3030),
                                            _mm512_or_si512(d4, _mm512_slli_epi32(d5, 8)));
      const int length = kWidth * count;
      for (int chunk = 0; chunk < 3 && 64 * chunk < length; ++chunk) {
        const __m512i pair_index = _mm512_loadu_si512(sixteen_field_layout.pair_index[chunk]);
        const __m512i tail_index = _mm512_loadu_si512(sixteen_field_layout.tail_index[chunk]);
        __m512i text = _mm512_permutex2var_epi8(head, pair_index, middle);
        text = _mm512_mask_permutexvar_epi8(text, sixteen_field_layout.tail_bytes[chunk],
                                            tail_index, tail);
        const int left = length - 64 * chunk;
        const __mmask64 store = left >= 64 ? ~__mmask64{0} : (__mmask64{1} << left) - 1;
        _mm512_mask_storeu_epi8(out + 64 * chunk, store, text);
      }
      return true;
    }
  }
  bool numbers = true;
  for (int k = 0; k < count; ++k) numbers &= f10_5(out + kWidth * k, values[k], dialect);
  return numbers;
}

#pragma GCC diagnostic pop

bool has_avx512() {
  static const bool has = __builtin_cpu_supports("avx512f") != 0 &&
                          __builtin_cpu_supports("avx512bw") != 0 &&
                          __builtin_cpu_supports("avx512vbmi") != 0;
  return has;
}
#endif

}  // namespace

bool field_path_available(FieldPath path) {
  switch (path) {
    case FieldPath::scalar:
    case FieldPath::best: return true;
#ifdef SOLWAVE_F10_5_AVX2
    case FieldPath::avx2: return has_avx2();
    case FieldPath::avx512: return has_avx512();
#else
    case FieldPath::avx2:
    case FieldPath::avx512: return false;
#endif
  }
  return false;
}

FieldPath best_field_path() {
  if (field_path_available(FieldPath::avx512)) return FieldPath::avx512;
  if (field_path_available(FieldPath::avx2)) return FieldPath::avx2;
  return FieldPath::scalar;
}

bool write_f10_5_fields(char* out, std::span<const float> values, Dialect dialect, FieldPath path) {
  static const FieldPath best = best_field_path();
  if (path == FieldPath::best || !field_path_available(path)) path = best;
  bool numbers = true;
  std::size_t at = 0;
#ifdef SOLWAVE_F10_5_AVX2
  if (path == FieldPath::avx512) {
    for (; at < values.size(); at += 16) {
      const int count = static_cast<int>(std::min<std::size_t>(16, values.size() - at));
      numbers &= sixteen_fields_avx512(out + kWidth * at, values.data() + at, count, dialect);
    }
  } else if (path == FieldPath::avx2) {
    for (; at < values.size(); at += 8) {
      const int count = static_cast<int>(std::min<std::size_t>(8, values.size() - at));
      numbers &= eight_fields_avx2(out + kWidth * at, values.data() + at, count, dialect);
    }
  }
#endif
  for (; at < values.size(); ++at) numbers &= f10_5(out + kWidth * at, values[at], dialect);
  return numbers;
}

}  // namespace detail

namespace {

// The records are made a batch at a time in the printer's block, so that
// the printer is asked for room once a batch, not once a record.
constexpr std::size_t kBatch = 64;
constexpr std::size_t kRecordRoom = detail::kFields * detail::kWidth + 1;  // and its '\n'

template <class Real>
void print_records(Printer& printer, std::span<const Real> values) {
  const Dialect dialect = printer.dialect();
  // Ten values a record, the last holding what is left; an empty list
  // prints one empty record.
  std::size_t records =
      std::max<std::size_t>(1, (values.size() + detail::kFields - 1) / detail::kFields);
  std::size_t at = 0;
  while (records > 0) {
    const std::size_t batch = std::min(kBatch, records);
    // Straight into the printer's block: the batch's records, and room for
    // the last field's edit to write past its ten columns.
    char* const begin = printer.record_space(batch * kRecordRoom + detail::f10_5_room);
    char* out = begin;
    for (std::size_t k = 0; k < batch; ++k) {
      const std::size_t count = std::min<std::size_t>(detail::kFields, values.size() - at);
      if constexpr (std::is_same_v<Real, float>) {
        detail::write_f10_5_fields(out, values.subspan(at, count), dialect);
      } else {
        for (std::size_t i = 0; i < count; ++i)
          detail::write_f(out + i * detail::kWidth, values[at + i], detail::kWidth, detail::kDigits,
                          dialect);
      }
      // After the fields: an edit may have written past its columns.
      out += count * detail::kWidth;
      *out++ = '\n';
      at += count;
    }
    printer.take_records(static_cast<std::size_t>(out - begin));
    records -= batch;
  }
}

}  // namespace

void print_10f10_5(Printer& printer, std::span<const float> values) {
  print_records(printer, values);
}

void print_10f10_5(Printer& printer, std::span<const double> values) {
  print_records(printer, values);
}

}  // namespace solwave::fio
