// Column 1 of each record read as a line printer's carriage control, as
// POSIX asa(1) renders it (the 1972 printout's PRINT 2000, FORMAT(1H1), was
// a new page; the ' ' that begins every other record, single spacing):
//
//   ' '  the rest of the record on the next line
//   '0'  a blank line, then the rest (double spacing)
//   '1'  a form feed, then the rest (a new page)
//   '+'  a carriage return instead of the previous line's end: overprint
//        (the first record's '+' is a ' ', as POSIX says)
//
// Any other character is a ' ' (POSIX leaves it open; BSD's asa does this),
// and so is an empty record. Column 1 is never printed. The last line ends
// with '\n'. gfortran and libf2c interpret none of this; `solwave run`
// does with --carriage asa.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace solwave::fio {

// Records in, the printer's bytes out.
class CarriageRenderer {
 public:
  void record(std::string_view record, std::string& out);  // record without its '\n'
  void finish(std::string& out);                           // ends the last line

 private:
  bool started_ = false;
  bool line_open_ = false;  // a line written, its end not yet
};

// A FILE* for the Printer that renders what is written to it, record by
// record ('\n' ends one), into target. With asa false it is target itself.
// finish() renders the end of the last line and flushes target (throws
// OutputError); the destructor closes the filter, never target.
class CarriageFilter {
 public:
  CarriageFilter(std::FILE* target, bool asa);
  CarriageFilter(const CarriageFilter&) = delete;
  CarriageFilter& operator=(const CarriageFilter&) = delete;
  ~CarriageFilter();

  std::FILE* file() const { return file_ ? file_ : target_; }
  void finish();

  // The cookie's write: public for the C callback.
  long write(const char* data, std::size_t size);

 private:
  std::FILE* target_;
  std::FILE* file_ = nullptr;
  CarriageRenderer renderer_;
  std::string partial_;  // a record whose '\n' has not come yet
};

}  // namespace solwave::fio
