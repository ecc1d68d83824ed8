// What `solwave plot` and `solwave analyze` share: reading their input (a
// deck or a printout) with its errors reported as the command reports
// them, and writing their output to a file or standard output.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "analysis/plot_request.hpp"
#include "analysis/series.hpp"
#include "fortran_io/deck_error.hpp"
#include "printout/printout_reader.hpp"

namespace solwave::cli {

// Writes text to path ("-": standard output). Returns 0, or 2 after a
// message.
inline int write_output(const std::string& path, std::string_view text) {
  std::FILE* out = path == "-" ? stdout : std::fopen(path.c_str(), "w");
  const std::string name = path == "-" ? "<stdout>" : path;
  if (!out) {
    fmt::print(stderr, "solwave: {}: error: cannot open for writing: {}\n", name,
               std::strerror(errno));
    return 2;
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const bool closed = path == "-" ? std::fflush(out) == 0 : std::fclose(out) == 0;
  if (!written || !closed) {
    fmt::print(stderr, "solwave: {}: error: cannot write: {}\n", name, std::strerror(errno));
    return 2;
  }
  return 0;
}

// Reads the input and calls use(series, name), which returns the exit
// status; any error of the input or of use becomes a message and status 2.
template <class Use>
int with_series(const std::string& path, Use&& use) {
  const std::string name = path == "-" ? "<stdin>" : path;
  try {
    const analysis::Series series = analysis::read_series(analysis::read_input(path), name, std::cerr);
    return use(series, name);
  } catch (const fio::DeckError& error) {
    fmt::print(stderr, "solwave: {}\n", error.what());
  } catch (const printout::PrintoutError& error) {
    fmt::print(stderr, "solwave: {}\n", error.what());
  } catch (const analysis::InputError& error) {
    fmt::print(stderr, "solwave: {}: error: {}\n", name, error.what());
  } catch (const analysis::PlotError& error) {
    fmt::print(stderr, "solwave: {}: error: {}\n", name, error.what());
  }
  return 2;
}

}  // namespace solwave::cli
