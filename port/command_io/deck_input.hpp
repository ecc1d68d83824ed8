// The deck a command reads, a file or standard input, read with read(2) so
// that a failing read is told apart from the end of the deck: an
// std::ifstream would see both as the end, and a directory, or a file the
// disk cannot give back, would read as an empty deck.
#pragma once

#include <istream>
#include <memory>
#include <stdexcept>
#include <streambuf>
#include <string>

namespace solwave::command_io {

// A path as messages name an input: "<stdin>" for "-", else the path
// quoted (quoting/printable.hpp).
std::string input_name(const std::string& path);

// The deck could not be opened, or is not something cards can be read from
// (a directory). what() is the message, without a place.
class DeckOpenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A read failed in the middle of the deck; what() is strerror's text.
class DeckReadError : public std::runtime_error {
 public:
  explicit DeckReadError(int code);
  int code() const { return code_; }

 private:
  int code_;
};

// Told around each read(2) of a deck that may wait (a pipe, a terminal, a
// FIFO: not a regular file), so that the command can first write out what
// it has printed: records then reach the output as the program prints them,
// not when the next 64 KiB of deck have come.
class DeckWaiter {
 public:
  virtual ~DeckWaiter() = default;
  virtual void before_read() = 0;  // may throw: the read is not made
  virtual void after_read() = 0;
};

class DeckInput {
 public:
  // path "-" is standard input. Throws DeckOpenError.
  explicit DeckInput(const std::string& path);
  DeckInput(const DeckInput&) = delete;
  DeckInput& operator=(const DeckInput&) = delete;
  ~DeckInput();

  // Reading it throws DeckReadError where a read fails (the stream's
  // exceptions() include badbit, so the error is not taken for the end).
  std::istream& stream() { return stream_; }
  const std::string& name() const { return name_; }  // input_name(path)
  bool regular_file() const { return regular_; }
  void set_waiter(DeckWaiter* waiter);

 private:
  class Buffer;
  std::string name_;
  int fd_ = -1;
  bool owns_fd_ = false;
  bool regular_ = false;
  std::unique_ptr<Buffer> buffer_;
  std::istream stream_;
};

}  // namespace solwave::command_io
