// The line printer and PRINT statements.
//
// Measured with gfortran 12 and libf2c alike (records_*.txt): no carriage
// control is interpreted, so 1H1 is just the character '1' in column 1;
// nX moves the position without writing, so an X at the end of a record
// leaves no trailing blanks ("(I2,5X)" prints " 1"), while a literal after
// it fills the gap ("(I2,3X,1H])" prints " 1   ]").
#include "printer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <system_error>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "edit_output.hpp"
#include "printer_writer.hpp"

namespace solwave::fio {

namespace {
// Records are passed to the FILE* in blocks of about this size, so that a
// long printout takes one write per block (bench/compare times the choice).
constexpr std::size_t flush_threshold = 1 << 16;
// The writer thread's blocks: as small as the synchronous ones (blocks of
// 256 KiB, 1 MiB and 4 MiB took more CPU time to a file and to a pipe
// alike: docs/performance.md).
constexpr std::size_t background_threshold = 1 << 16;

// Copies n bytes to a block the writer thread will write, with
// non-temporal stores where there are (SSE2, every x86-64): the bytes go to
// memory without taking the block's lines into this processor's cache. A
// block's memory comes back from the thread with its lines in the other
// processor's cache, where the kernel read them, and an ordinary store
// takes each line back across; a non-temporal one does not
// (docs/performance.md, "The writer thread"). The records themselves are
// made in a buffer that never leaves this thread.
void copy_to_block(char* to, const char* from, std::size_t n) {
#if defined(__SSE2__)
  // Up to a 16-byte boundary of to, then 64 bytes a step, then the rest.
  std::size_t head = (16 - (reinterpret_cast<std::uintptr_t>(to) & 15)) & 15;
  head = std::min(head, n);
  std::memcpy(to, from, head);
  to += head;
  from += head;
  n -= head;
  for (; n >= 64; n -= 64, to += 64, from += 64) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(from));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 16));
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 32));
    const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 48));
    _mm_stream_si128(reinterpret_cast<__m128i*>(to), a);
    _mm_stream_si128(reinterpret_cast<__m128i*>(to + 16), b);
    _mm_stream_si128(reinterpret_cast<__m128i*>(to + 32), c);
    _mm_stream_si128(reinterpret_cast<__m128i*>(to + 48), d);
  }
  std::memcpy(to, from, n);
  // Non-temporal stores are weakly ordered: all of them before the block
  // is handed over.
  _mm_sfence();
#else
  std::memcpy(to, from, n);
#endif
}

OutputError write_failure(int code) {
  return OutputError(
      fmt::format("cannot write the printout: {}", code ? std::strerror(code) : "write error"));
}

// Writes one block and flushes the FILE: 0, or the errno of the failure
// (EIO when there is none).
int write_block(std::FILE* out, std::string_view block) {
  errno = 0;
  bool ok = std::fwrite(block.data(), 1, block.size(), out) == block.size();
  ok = std::fflush(out) == 0 && ok;
  if (ok) return 0;
  const int code = errno ? errno : EIO;
  std::clearerr(out);
  return code;
}

// The room a block is kept at: the threshold, and a line printer's record
// and an edit's room past it (a longer record grows the block).
constexpr std::size_t block_room(std::size_t threshold) { return threshold + 256; }
}  // namespace

Printer::Printer(Dialect dialect, std::FILE* out, bool background) : dialect_(dialect), out_(out) {
  if (!out_) return;
  // Without a thread to be had (a process limit), the printer writes
  // the blocks itself, as it does without background.
  if (background) {
    try {
      writer_ = std::make_unique<BlockWriter>(out_, &write_block);
    } catch (const std::system_error&) {
    }
  }
  threshold_ = writer_ ? background_threshold : flush_threshold;
  buffer_.resize(block_room(threshold_));
}

Printer::~Printer() {
  // Only what is left: after a flush() the FILE holds nothing of ours, and
  // may be gone already.
  try {
    if (used_ != 0) flush();
  } catch (const OutputError&) {
    // A destructor cannot report it; flush() before the end to see it.
  }
  writer_.reset();  // ends the thread, which has nothing left to write
}

void Printer::write_record(std::string_view record) {
  std::memcpy(record_space(record.size()), record.data(), record.size());
  take_record(record.size());
}

const std::string& Printer::text() const {
  if (!out_) return buffer_;
  unwritten_.assign(buffer_.data(), used_);
  return unwritten_;
}

char* Printer::record_space(std::size_t n) {
  // With a FILE* this grows buffer_ only for a record longer than the room
  // a block is kept at.
  if (buffer_.size() - used_ < n + 1)
    buffer_.resize(out_ ? std::max(used_ + n + 1, block_room(threshold_)) : used_ + n + 1);
  return buffer_.data() + used_;
}

void Printer::take_record(std::size_t length) {
  buffer_[used_ + length] = '\n';
  take_records(length + 1);
}

void Printer::take_records(std::size_t bytes) {
  used_ += bytes;
  if (!out_) {
    buffer_.resize(used_);
    return;
  }
  if (used_ < threshold_) return;
  pass_on();
  if (block_callback_) block_callback_();
}

void Printer::pass_on() {
  if (!writer_) {
    flush();
    return;
  }
  const int code = hand_to_writer();
  used_ = 0;
  if (code) throw write_failure(code);
}

int Printer::hand_to_writer() {
  if (used_ == 0) return 0;
  // block_ comes back as a block the thread has written, or empty.
  if (block_.size() < used_) block_.resize(std::max(used_, block_room(threshold_)));
  copy_to_block(block_.data(), buffer_.data(), used_);
  return writer_->hand(block_, used_);
}

void Printer::flush() {
  if (!out_) return;  // the printout stays in buffer_ for text()
  if (writer_) {
    hand_to_writer();  // a failure is the one wait() returns
    used_ = 0;
    if (const int code = writer_->wait()) throw write_failure(code);
    return;
  }
  const int code = write_block(out_, std::string_view(buffer_.data(), used_));
  used_ = 0;  // written or lost: never written twice
  if (code) throw write_failure(code);
}

PrintStatement::PrintStatement(Printer& printer, const Format& format)
    : printer_(printer), cursor_(format) {
  // A line printer's width and an edit's room: no growth per item.
  record_.resize(136 + detail::write_f_room);
}

char* PrintStatement::room_at_position(std::size_t n) {
  // X3.9-1978 13.5.3: position_ may lie past the end after nX; the gap is
  // blank. It never lies before the end (no T edits here).
  const std::size_t needed = position_ + n;
  if (needed > record_.size()) record_.resize(std::max(needed, 2 * record_.size()));
  if (position_ > length_) {
    std::memset(record_.data() + length_, ' ', position_ - length_);
    length_ = position_;
  }
  return record_.data() + length_;
}

void PrintStatement::literal(std::string_view text) {
  std::memcpy(room_at_position(text.size()), text.data(), text.size());
  length_ += text.size();
  position_ = length_;
}

void PrintStatement::skip(int n) { position_ += static_cast<std::size_t>(n); }

void PrintStatement::next_record() {
  printer_.write_record(std::string_view(record_.data(), length_));
  length_ = 0;
  position_ = 0;
}

namespace {
[[noreturn]] void wrong_type(const DataEdit& edit, const char* item) {
  std::string descriptor = edit.descriptor == 'F' ? fmt::format("F{}.{}", edit.width, edit.digits)
                                                  : fmt::format("I{}", edit.width);
  throw std::logic_error(fmt::format("{} item for the edit descriptor {}", item, descriptor));
}
}  // namespace

void PrintStatement::put(int value) {
  DataEdit edit = cursor_.next_data_edit(*this);
  if (edit.descriptor != 'I') wrong_type(edit, "an INTEGER");
  scratch_.clear();
  edit_i(scratch_, value, edit.width);
  literal(scratch_);
}

void PrintStatement::put(float value) {
  DataEdit edit = cursor_.next_data_edit(*this);
  if (edit.descriptor != 'F') wrong_type(edit, "a REAL");
  const std::size_t w = static_cast<std::size_t>(edit.width);
  char* field = room_at_position(std::max<std::size_t>(w, detail::write_f_room));
  detail::write_f(field, value, edit.width, edit.digits, printer_.dialect());
  length_ += w;
  position_ = length_;
}

void PrintStatement::put(double value) {
  DataEdit edit = cursor_.next_data_edit(*this);
  if (edit.descriptor != 'F') wrong_type(edit, "a DOUBLE PRECISION");
  const std::size_t w = static_cast<std::size_t>(edit.width);
  char* field = room_at_position(std::max<std::size_t>(w, detail::write_f_room));
  detail::write_f(field, value, edit.width, edit.digits, printer_.dialect());
  length_ += w;
  position_ = length_;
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
