// bench_exhaustive_f_edit: every one of the 2^32 float bit patterns through
// F10.5 (FORMAT 2003, the printout's positions) by the exact path of
// edit_f and by the general path (fmt), in both dialects; counts the
// patterns whose texts differ and prints the first few. The stratified
// check in the test suite is tests/fortran_io/edit_f_exact_test.cpp; this
// is the whole of it, too long for the suite (minutes; docs/performance.md
// has the result).
//
// --path record checks instead the printout's own F10.5 digit generator
// (fixed_record.hpp): detail::write_f10_5 field by field and
// detail::write_f10_5_fields on ten consecutive patterns at once, a
// record, by each of its vector paths the processor has (AVX2, eight and
// two; AVX-512, ten of sixteen lanes), against the exact path, or with
// --reference general against fmt, and the flags they return (whether the
// fields printed as numbers, which the blow-up watch trusts). The exact path agrees with fmt on every
// float in F10.5 (the default run), so the faster reference suffices.
//
//   bench_exhaustive_f_edit [--threads T] [--field W.D] [--dialects gfortran|both]
//                           [--path exact|record] [--reference exact|general]
#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "fortran_io/edit_output.hpp"
#include "fortran_io/fixed_record.hpp"

int main(int argc, char** argv) {
  using namespace solwave::fio;
  int threads = static_cast<int>(std::thread::hardware_concurrency());
  int w = 10, d = 5;
  bool both = true;
  bool record = false;            // --path record: write_f10_5 is the one checked
  bool general_reference = true;  // the exact path is checked against fmt
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view arg = argv[i];
    if (arg == "--threads") {
      threads = std::atoi(argv[i + 1]);
    } else if (arg == "--field") {
      if (std::sscanf(argv[i + 1], "%d.%d", &w, &d) != 2) return 2;
    } else if (arg == "--dialects") {
      both = std::string_view(argv[i + 1]) == "both";
    } else if (arg == "--path") {
      record = std::string_view(argv[i + 1]) == "record";
      if (record) general_reference = false;
    } else if (arg == "--reference") {
      general_reference = std::string_view(argv[i + 1]) == "general";
    } else {
      std::fprintf(stderr,
                   "usage: bench_exhaustive_f_edit [--threads T] [--field W.D] "
                   "[--dialects gfortran|both] [--path exact|record] "
                   "[--reference exact|general]\n");
      return 2;
    }
  }
  if (threads < 1) threads = 1;
  if (record && (w != 10 || d != 5)) {
    std::fprintf(stderr, "bench_exhaustive_f_edit: --path record is F10.5 only\n");
    return 2;
  }
  // The record path's vector paths this processor has (the scalar one is
  // write_f10_5 itself, checked field by field).
  constexpr int kPaths = 2;
  detail::FieldPath vector_paths[kPaths];
  int paths = 0;
  std::string path_names = "record(scalar";
  for (detail::FieldPath path : {detail::FieldPath::avx2, detail::FieldPath::avx512}) {
    if (!detail::field_path_available(path)) continue;
    vector_paths[paths++] = path;
    path_names += path == detail::FieldPath::avx2 ? ",avx2" : ",avx512";
  }
  path_names += ")";
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::uint64_t> next{0}, checked{0}, differing{0};
  std::mutex print;
  constexpr std::uint64_t kSlice = 1 << 20;
  auto work = [&] {
    std::string exact, general;
    std::uint64_t mine = 0, bad = 0;
    for (;;) {
      const std::uint64_t begin = next.fetch_add(kSlice);
      if (begin >= (1ull << 32)) break;
      // Ten consecutive patterns at a time: a record, as the printout's
      // table makes them (the slice's last group is shorter).
      for (std::uint64_t group = begin; group < begin + kSlice; group += 10) {
        const int count = static_cast<int>(std::min<std::uint64_t>(10, begin + kSlice - group));
        float values[10];
        for (int k = 0; k < count; ++k)
          values[k] = std::bit_cast<float>(static_cast<std::uint32_t>(group + k));
        const std::span<const float> fields_in(values, static_cast<std::size_t>(count));
        for (Dialect dialect : {Dialect::gfortran, Dialect::f2c}) {
          if (dialect == Dialect::f2c && !both) continue;
          // The record path: the fields at once, by each vector path, and
          // the group's number flag.
          char fields[kPaths][10 * 10 + detail::f10_5_room];
          bool group_numbers[kPaths] = {};
          if (record)
            for (int p = 0; p < paths; ++p)
              group_numbers[p] =
                  detail::write_f10_5_fields(fields[p], fields_in, dialect, vector_paths[p]);
          bool all_numbers = true;
          for (int k = 0; k < count; ++k) {
            const std::uint64_t bits = group + k;
            const float value = values[k];
            exact.clear();
            general.clear();
            bool wrong = false;
            if (record) {
              char field[detail::f10_5_room];
              const bool number = detail::write_f10_5(field, value, dialect);
              exact.assign(field, 10);
              // The flag the blow-up watch trusts: a number exactly when
              // the text holds no character of NaN, Infinity or asterisks.
              const bool looks = exact.find_first_of("*NnIi") == std::string::npos;
              all_numbers &= looks;
              wrong = number != looks;
              for (int p = 0; p < paths; ++p)
                wrong |= std::string_view(fields[p] + 10 * k, 10) != exact;
            } else {
              edit_f(exact, value, w, d, dialect);
            }
            if (general_reference)
              detail::edit_f_general(general, static_cast<double>(value), w, d, dialect);
            else edit_f(general, value, w, d, dialect);
            ++mine;
            if ((exact != general || wrong) && ++bad <= 10) {
              std::lock_guard<std::mutex> lock(print);
              std::printf("DIFFERENT %08llx %s: checked [%s] group [%.10s]%s reference [%s]\n",
                          static_cast<unsigned long long>(bits),
                          dialect == Dialect::f2c ? "f2c" : "gfortran", exact.c_str(),
                          record && paths > 0 ? fields[0] + 10 * k : "", wrong ? " (wrong)" : "",
                          general.c_str());
            }
          }
          for (int p = 0; record && p < paths; ++p) {
            if (group_numbers[p] != all_numbers && ++bad <= 10) {
              std::lock_guard<std::mutex> lock(print);
              std::printf("DIFFERENT group %08llx path %d: wrong number flag\n",
                          static_cast<unsigned long long>(group), p);
            }
          }
        }
      }
    }
    checked += mine;
    differing += bad;
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& thread : pool) thread.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "field=F%d.%d path=%s reference=%s dialects=%s floats=4294967296 edits=%llu "
      "differing=%llu threads=%d seconds=%.0f\n",
      w, d, !record ? "exact" : path_names.c_str(), general_reference ? "general" : "exact",
      both ? "gfortran,f2c" : "gfortran", static_cast<unsigned long long>(checked.load()),
      static_cast<unsigned long long>(differing.load()), threads, seconds);
  return differing.load() == 0 ? 0 : 1;
}
