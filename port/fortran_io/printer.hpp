// The line printer: formatted output statements (PRINT fmt, list) building
// records, and the sink the records go to.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "dialect.hpp"
#include "format.hpp"

namespace solwave::fio {

class BlockWriter;  // printer_writer.hpp

// Failure to write the printout (a full disk, a closed file).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collects records, each ended by '\n'. With a FILE* it writes through a
// buffer; without one it keeps the whole printout for text().
//
// With background true (and a FILE*), the blocks are written to the FILE by
// a thread of the Printer's own (printer_writer.hpp), so that writing them
// overlaps making the next records: the blocks in the order they were
// made, each a copy of the records (made on the caller's thread, in a
// buffer that stays there), the FILE touched by that thread alone until
// flush() returns. A failed write is thrown as OutputError by the next
// write_record() or flush(); blocks after it are dropped, never written.
//
// The printer knows records as bytes ended by '\n', nothing of what they
// say: what watches a run watches its state (deck/blowup_watch.hpp).
class Printer {
 public:
  explicit Printer(Dialect dialect, std::FILE* out = nullptr, bool background = false);
  Printer(const Printer&) = delete;
  Printer& operator=(const Printer&) = delete;
  ~Printer();  // flushes what is left, ignoring errors

  Dialect dialect() const { return dialect_; }
  void write_record(std::string_view record);
  // A record made in place: record_space(n) gives room for n characters
  // where the next record goes; take_record(length) takes the first length
  // of them (length <= n) as that record, as write_record would. Nothing
  // else may be done with the Printer between the two.
  char* record_space(std::size_t n);
  void take_record(std::size_t length);
  // Records made in place in the room of record_space(), each ended by
  // '\n' by the caller: takes the first bytes of it, whole records, as
  // take_record would one by one.
  void take_records(std::size_t bytes);
  // Writes out everything so far and waits until it is written; throws
  // OutputError.
  void flush();
  // Without a FILE*, the printout; with one, the records not yet passed on.
  const std::string& text() const;
  // With a FILE*: called after each block is passed on to it (or to the
  // writer thread), for the command's checks for a signal and for a failed
  // write. It may throw: the block is passed on all the same.
  void set_block_callback(std::function<void()> callback) { block_callback_ = std::move(callback); }

 private:
  void pass_on();  // the buffer to the FILE, or to the writer thread
  // A copy of the buffer to the writer thread (as BlockWriter::hand).
  int hand_to_writer();

  Dialect dialect_;
  std::FILE* out_;
  // The records so far are buffer_[0, used_). With a FILE*, buffer_ is kept
  // at the size of a block and room to spare, so that a record is made in
  // it without growing it; without one, buffer_ is the printout, used_ long.
  std::string buffer_;
  std::size_t used_ = 0;
  std::size_t threshold_ = 0;  // with a FILE*: a block this full is passed on
  // With background: the block being handed to the writer thread, a copy
  // of buffer_ (buffer_ stays with this thread, in its cache).
  std::string block_;
  mutable std::string unwritten_;  // for text() with a FILE*
  std::function<void()> block_callback_;
  std::unique_ptr<BlockWriter> writer_;  // with background
};

// One PRINT statement: construct, put() each item of the list in order,
// then end(), which writes the last record.
class PrintStatement : private FormatContext {
 public:
  PrintStatement(Printer& printer, const Format& format);
  void put(int value);
  void put(float value);
  void put(double value);
  void end();

 private:
  void literal(std::string_view text) override;
  void skip(int n) override;
  void next_record() override;
  // Extends the record to position_ (blanks in the gap an nX leaves) and
  // makes room for n characters there; returns where they go.
  char* room_at_position(std::size_t n);

  Printer& printer_;
  FormatCursor cursor_;
  // The record is built in place: record_[0, length_) is what it holds so
  // far; record_ is kept longer, so that an edit can write its whole field
  // (and a little past it) without a check per character.
  std::string record_;
  std::size_t length_ = 0;
  std::size_t position_ = 0;  // column where the next character goes (0-based)
  std::string scratch_;       // for Iw
  bool ended_ = false;
};

}  // namespace solwave::fio
