// The line printer and PRINT statements.
//
// Measured with gfortran 12 and libf2c alike (records_*.txt): no carriage
// control is interpreted, so 1H1 is just the character '1' in column 1;
// nX moves the position without writing, so an X at the end of a record
// leaves no trailing blanks ("(I2,5X)" prints " 1"), while a literal after
// it fills the gap ("(I2,3X,1H])" prints " 1   ]").
#include "printer.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "edit_output.hpp"

namespace solwave::fio {

namespace {
// Records are passed to the FILE* in blocks of about this size.
constexpr std::size_t flush_threshold = 1 << 16;
}  // namespace

Printer::Printer(Dialect dialect, std::FILE* out) : dialect_(dialect), out_(out) {
  if (out_) buffer_.reserve(flush_threshold + 256);
}

Printer::~Printer() {
  try {
    flush();
  } catch (const OutputError&) {
    // A destructor cannot report it; flush() before the end to see it.
  }
}

void Printer::write_record(std::string_view record) {
  buffer_.append(record);
  buffer_.push_back('\n');
  if (out_ && buffer_.size() >= flush_threshold) flush();
}

void Printer::flush() {
  if (!out_) return;  // the printout stays in buffer_ for text()
  std::string pending;
  pending.swap(buffer_);  // written or lost: never written twice
  buffer_.reserve(flush_threshold + 256);
  errno = 0;
  bool ok = std::fwrite(pending.data(), 1, pending.size(), out_) == pending.size();
  ok = std::fflush(out_) == 0 && ok;
  if (!ok) {
    int code = errno;
    std::clearerr(out_);
    throw OutputError(fmt::format("cannot write the printout: {}",
                                  code ? std::strerror(code) : "write error"));
  }
}

PrintStatement::PrintStatement(Printer& printer, const Format& format)
    : printer_(printer), cursor_(format) {
  record_.reserve(136);  // a line printer's width; no growth per item
}

void PrintStatement::literal(std::string_view text) {
  // X3.9-1978 13.5.3: position_ may lie past the end after nX; the gap is
  // blank. It never lies before the end (no T edits here).
  if (position_ > record_.size()) record_.resize(position_, ' ');
  record_.append(text);
  position_ = record_.size();
}

void PrintStatement::skip(int n) { position_ += static_cast<std::size_t>(n); }

void PrintStatement::next_record() {
  printer_.write_record(record_);
  record_.clear();
  position_ = 0;
}

namespace {
[[noreturn]] void wrong_type(const DataEdit& edit, const char* item) {
  std::string descriptor = edit.descriptor == 'F'
                               ? fmt::format("F{}.{}", edit.width, edit.digits)
                               : fmt::format("I{}", edit.width);
  throw std::logic_error(fmt::format("{} item for the edit descriptor {}", item, descriptor));
}
}  // namespace

void PrintStatement::put(int value) {
  DataEdit edit = cursor_.next_data_edit(*this);
  if (edit.descriptor != 'I') wrong_type(edit, "an INTEGER");
  if (position_ > record_.size()) record_.resize(position_, ' ');
  edit_i(record_, value, edit.width);
  position_ = record_.size();
}

void PrintStatement::put(float value) {
  DataEdit edit = cursor_.next_data_edit(*this);
  if (edit.descriptor != 'F') wrong_type(edit, "a REAL");
  if (position_ > record_.size()) record_.resize(position_, ' ');
  edit_f(record_, value, edit.width, edit.digits, printer_.dialect());
  position_ = record_.size();
}

void PrintStatement::put(double value) {
  DataEdit edit = cursor_.next_data_edit(*this);
  if (edit.descriptor != 'F') wrong_type(edit, "a DOUBLE PRECISION");
  if (position_ > record_.size()) record_.resize(position_, ' ');
  edit_f(record_, value, edit.width, edit.digits, printer_.dialect());
  position_ = record_.size();
}

void PrintStatement::end() {
  if (ended_) return;
  // X3.9-1978 13.3: literals, nX and '/' up to the next data edit, then
  // the statement's last record. An empty list prints the literals before
  // the first data edit: " VELOCITIES= ".
  cursor_.finish(*this);
  next_record();
  ended_ = true;
}

}  // namespace solwave::fio
