#include "command_io/deck_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "quoting/printable.hpp"

namespace solwave::command_io {

std::string input_name(const std::string& path) {
  return path == "-" ? "<stdin>" : quoting::printable(path);
}

DeckReadError::DeckReadError(int code) : std::runtime_error(std::strerror(code)), code_(code) {}

// A read-only stream buffer over a file descriptor. Reads as much as one
// read(2) gives, so that a deck typed or piped in is read card by card as it
// comes; with a DeckWaiter that writes out the printout before each read
// that may wait, earlier runs print before later cards exist.
class DeckInput::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd) {}
  DeckWaiter* waiter = nullptr;

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    ssize_t n;
    if (waiter) waiter->before_read();
    do {
      n = ::read(fd_, data_.data(), data_.size());
    } while (n < 0 && errno == EINTR);
    const int code = errno;
    if (waiter) waiter->after_read();
    errno = code;
    if (n < 0) throw DeckReadError(errno);
    if (n == 0) return traits_type::eof();
    setg(data_.data(), data_.data(), data_.data() + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  int fd_;
  std::array<char, 1 << 16> data_;
};

DeckInput::DeckInput(const std::string& path) : name_(input_name(path)), stream_(nullptr) {
  if (path == "-") {
    fd_ = STDIN_FILENO;
  } else {
    do {
      fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) throw DeckOpenError(std::string("cannot open the deck: ") + std::strerror(errno));
    owns_fd_ = true;
  }
  struct stat status {};
  const bool examined = ::fstat(fd_, &status) == 0;
  regular_ = examined && S_ISREG(status.st_mode);
  if (examined && S_ISDIR(status.st_mode)) {
    if (owns_fd_) ::close(fd_);
    throw DeckOpenError("cannot read the deck: it is a directory, not a file of cards");
  }
  buffer_ = std::make_unique<Buffer>(fd_);
  stream_.rdbuf(buffer_.get());
  stream_.exceptions(std::ios::badbit);
}

void DeckInput::set_waiter(DeckWaiter* waiter) { buffer_->waiter = regular_ ? nullptr : waiter; }

DeckInput::~DeckInput() {
  if (owns_fd_) ::close(fd_);
}

}  // namespace solwave::command_io
