// A whole printout: PrintoutStream (printout_stream.cpp) run to the end,
// every table kept, so that there is one parser of printouts.
#include "printout/printout_reader.hpp"

#include <fmt/format.h>

#include <sstream>

#include "fortran_io/deck_error.hpp"
#include "printout/printout_stream.hpp"

namespace solwave::printout {

PrintoutError::PrintoutError(const std::string& name, int line, const std::string& message)
    : std::runtime_error(fmt::format("{}:{}: error: {}", name, line, message)), line_(line) {}

Printout read_printout(std::string_view text, const std::string& name) {
  std::istringstream in{std::string(text)};
  PrintoutStream stream(in, name);
  Printout printout;
  for (;;) {
    switch (stream.next()) {
      case PrintoutStream::Item::run: printout.runs.push_back(stream.run()); break;
      case PrintoutStream::Item::table:
        printout.runs.back().tables.push_back(stream.table());
        break;
      case PrintoutStream::Item::end: return printout;
    }
  }
}

}  // namespace solwave::printout
