#include "command_io/output_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <new>
#include <string.h>
#include <utility>

#include "quoting/printable.hpp"

namespace solwave::command_io {
namespace {

// The identity of a file: the same device and inode is the same file,
// whatever the path.
struct Identity {
  dev_t device;
  ino_t inode;
};

bool identify(const std::string& path, Identity& identity) {
  struct stat status {};
  const int result = path == "-" ? ::fstat(STDIN_FILENO, &status) : ::stat(path.c_str(), &status);
  if (result != 0) return false;
  identity = {status.st_dev, status.st_ino};
  return true;
}

std::string open_failure(int code) {
  return std::string("cannot open for writing: ") + std::strerror(code);
}

// The file open(O_CREAT) makes for a path that names no file: the path, or
// the target of the dangling symbolic link (or chain of them) it names.
std::string path_to_create(std::string path) {
  for (int hops = 0; hops < 40; ++hops) {
    char target[PATH_MAX];
    const ssize_t n = ::readlink(path.c_str(), target, sizeof target);
    if (n <= 0 || n == static_cast<ssize_t>(sizeof target)) return path;
    std::filesystem::path next(std::string(target, static_cast<std::size_t>(n)));
    if (next.is_relative()) next = std::filesystem::path(path).parent_path() / next;
    path = next.string();
  }
  return path;  // a loop: open() will say so
}

extern "C" ssize_t cookie_write(void* cookie, const char* data, std::size_t size) {
  return static_cast<OutputFile*>(cookie)->write_bytes(data, size);
}
extern "C" int cookie_close(void*) { return 0; }  // close() closes the descriptor

}  // namespace

std::string output_name(const std::string& path) {
  return path == "-" ? "<stdout>" : quoting::printable(path);
}

OutputFile::OutputFile(const std::string& path, const std::vector<std::string>& inputs,
                       std::string what, Records records)
    : path_(path), name_(output_name(path)), what_(std::move(what)), records_(records) {
  struct stat status {};
  const bool exists =
      path == "-" ? ::fstat(STDOUT_FILENO, &status) == 0 : ::stat(path.c_str(), &status) == 0;
  const int stat_error = errno;
  // Only a regular file can be both: a terminal or a pipe is on both ends of
  // an interactive command without harm.
  if (exists && S_ISREG(status.st_mode)) {
    for (const std::string& input : inputs) {
      Identity identity{};
      if (!identify(input, identity)) continue;
      if (identity.device == status.st_dev && identity.inode == status.st_ino) {
        const std::string input_name = input == "-" ? "<stdin>" : quoting::printable(input);
        throw OutputFileError(name_, input_name == name_
                                         ? "not written: the output " + name_ + " is also an input"
                                         : "not written: the output " + name_ +
                                               " (the same file as " + input_name +
                                               ") is also an input");
      }
    }
  }
  device_ = exists && (S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode));
  if (path == "-") {
    fd_ = STDOUT_FILENO;
    regular_ = false;  // the shell opened it: never emptied or locked here
    takes_back_ = exists && S_ISREG(status.st_mode);
  } else if (exists) {
    if (S_ISDIR(status.st_mode)) throw OutputFileError(name_, open_failure(EISDIR));
    // Opened now, so that what cannot be written is told before the run;
    // without O_TRUNC, so that nothing is lost until there is output.
    do {
      fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) throw OutputFileError(name_, open_failure(errno));
    owns_fd_ = true;
    regular_ = S_ISREG(status.st_mode);
    takes_back_ = regular_;
    if (regular_ && ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int code = errno;
      ::close(fd_);
      fd_ = -1;
      throw OutputFileError(name_, code == EWOULDBLOCK
                                       ? std::string("not written: another process is writing "
                                                     "it (it holds a lock on it)")
                                       : open_failure(code));
    }
  } else {
    // Made with its first record; the directory it is to be made in (a
    // dangling link's target's) must be there and writable.
    if (stat_error != ENOENT) throw OutputFileError(name_, open_failure(stat_error));
    std::filesystem::path parent = std::filesystem::path(path_to_create(path)).parent_path();
    if (parent.empty()) parent = ".";
    if (::access(parent.c_str(), W_OK | X_OK) != 0)
      throw OutputFileError(name_, open_failure(errno));
    regular_ = true;
    takes_back_ = true;
  }
  cookie_io_functions_t functions{};
  functions.write = &cookie_write;
  functions.close = &cookie_close;
  file_ = ::fopencookie(this, "w", functions);
  if (!file_) {
    if (owns_fd_) ::close(fd_);
    throw std::bad_alloc();
  }
  std::setvbuf(file_, nullptr, _IONBF, 0);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
  if (owns_fd_ && fd_ >= 0) ::close(fd_);
}

bool OutputFile::start() {
  if (started_) return true;
  if (fd_ < 0) {
    do {
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | O_NOCTTY, 0666);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) return false;
    owns_fd_ = true;
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) return false;
    struct stat status {};
    takes_back_ = ::fstat(fd_, &status) == 0 && S_ISREG(status.st_mode);
    regular_ = takes_back_;
  }
  if (regular_ && (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) < 0)) return false;
  started_ = true;
  return true;
}

void OutputFile::take_back_unfinished_record() {
  if (!takes_back_ || unfinished_ == 0) return;
  const int code = errno;
  // Only when the file ends with this command's bytes: a file another
  // process appends to (standard output opened with >>) is left alone.
  const off_t end = ::lseek(fd_, 0, SEEK_CUR);
  struct stat status {};
  if (end >= static_cast<off_t>(unfinished_) && ::fstat(fd_, &status) == 0 &&
      status.st_size == end) {
    const off_t whole = end - static_cast<off_t>(unfinished_);
    if (::ftruncate(fd_, whole) == 0) {
      ::lseek(fd_, whole, SEEK_SET);
      unfinished_ = 0;
    }
  }
  errno = code;
}

bool OutputFile::write_out(const char* data, std::size_t size, bool lines) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      take_back_unfinished_record();
      return false;
    }
    const auto written = static_cast<std::size_t>(n);
    const void* newline = lines ? ::memrchr(data, '\n', written) : nullptr;
    unfinished_ =
        newline ? static_cast<std::size_t>(data + written - (static_cast<const char*>(newline) + 1))
                : unfinished_ + written;
    data += written;
    size -= written;
  }
  return true;
}

bool OutputFile::failed() {
  error_ = errno ? errno : EIO;
  return false;
}

long OutputFile::write_bytes(const char* data, std::size_t size) {
  // After a failed write nothing more is written, and every byte counts as
  // taken (see file()): error() and close() tell the failure.
  const long taken = static_cast<long>(size);
  if (error_) return taken;
  const void* newline = size ? ::memrchr(data, '\n', size) : nullptr;
  if (!newline) {
    partial_.append(data, size);
    return taken;
  }
  const std::size_t whole = static_cast<const char*>(newline) - data + 1;
  const bool lines = records_ == Records::lines;
  if (!start()) return failed(), taken;
  if (!partial_.empty()) {
    if (!write_out(partial_.data(), partial_.size(), lines)) return failed(), taken;
    partial_.clear();
  }
  if (!write_out(data, whole, lines)) return failed(), taken;
  partial_.assign(data + whole, size - whole);
  return taken;
}

bool OutputFile::write_record(std::string_view bytes) {
  if (error_) return false;
  if (!start()) return failed();
  if (!partial_.empty()) {
    if (!write_out(partial_.data(), partial_.size(), false)) return failed();
    partial_.clear();
  }
  if (!write_out(bytes.data(), bytes.size(), false)) return failed();
  if (records_ == Records::lines) unfinished_ = 0;
  return true;
}

void OutputFile::close(bool complete) {
  bool ok = error_ == 0;
  int code = error_;
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (ok && (!partial_.empty() || (complete && !started_))) {
    ok = start() && write_out(partial_.data(), partial_.size(), false);
    if (!ok) code = errno;
    partial_.clear();
  }
  // A document the command could not finish is not left cut short.
  if (ok && !complete && records_ == Records::document) take_back_unfinished_record();
  unfinished_ = 0;
  if (owns_fd_ && fd_ >= 0) {
    if (::close(fd_) != 0 && ok) {
      ok = false;
      code = errno;
    }
    fd_ = -1;
    owns_fd_ = false;
  }
  if (!ok) throw OutputFileError(name_, "cannot write " + what_ + ": " + std::strerror(code));
}

}  // namespace solwave::command_io
