#include "cli/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <string.h>
#include <filesystem>
#include <utility>

namespace solwave::cli {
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

extern "C" ssize_t cookie_write(void* cookie, const char* data, std::size_t size) {
  return static_cast<OutputFile*>(cookie)->write_bytes(data, size);
}
extern "C" int cookie_close(void*) { return 0; }  // close() closes the descriptor

volatile std::sig_atomic_t caught_signal = 0;
volatile std::sig_atomic_t safe_to_die = 0;

extern "C" void on_termination_signal(int signal_number) {
  if (safe_to_die) {
    // Everything printed is out: end now, by the signal's default action
    // (delivered when this handler returns, the signal being blocked in it).
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  caught_signal = signal_number;
}

}  // namespace

OutputFile::OutputFile(const std::string& path, const std::vector<std::string>& inputs,
                       std::string what)
    : name_(path == "-" ? "<stdout>" : path), what_(std::move(what)) {
  struct stat status {};
  const bool exists =
      path == "-" ? ::fstat(STDOUT_FILENO, &status) == 0 : ::stat(path.c_str(), &status) == 0;
  // Only a regular file can be both: a terminal or a pipe is on both ends of
  // an interactive command without harm.
  if (exists && S_ISREG(status.st_mode)) {
    for (const std::string& input : inputs) {
      Identity identity{};
      if (!identify(input, identity)) continue;
      if (identity.device == status.st_dev && identity.inode == status.st_ino) {
        const std::string input_name = input == "-" ? "<stdin>" : input;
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
    // Created with its first byte; its directory must be there and writable.
    if (errno != ENOENT) throw OutputFileError(name_, open_failure(errno));
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (parent.empty()) parent = ".";
    if (::access(parent.c_str(), W_OK | X_OK) != 0)
      throw OutputFileError(name_, open_failure(errno));
    regular_ = true;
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
      fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | O_NOCTTY, 0666);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) return false;
    owns_fd_ = true;
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) return false;
  }
  if (regular_ && (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) < 0)) return false;
  started_ = true;
  return true;
}

bool OutputFile::write_all(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

long OutputFile::write_bytes(const char* data, std::size_t size) {
  // After a failed write nothing more is written, and every byte counts as
  // taken (see file()): error() and close() tell the failure.
  if (error_) return static_cast<long>(size);
  auto failed = [&] {
    error_ = errno ? errno : EIO;
    return static_cast<long>(size);
  };
  const void* newline = size ? ::memrchr(data, '\n', size) : nullptr;
  if (!newline) {
    partial_.append(data, size);
    return static_cast<long>(size);
  }
  const std::size_t whole = static_cast<const char*>(newline) - data + 1;
  if (!start()) return failed();
  if (!partial_.empty()) {
    if (!write_all(partial_.data(), partial_.size())) return failed();
    partial_.clear();
  }
  if (!write_all(data, whole)) return failed();
  partial_.assign(data + whole, size - whole);
  return static_cast<long>(size);
}

void OutputFile::close(bool complete) {
  bool ok = error_ == 0;
  int code = error_;
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (ok && (!partial_.empty() || (complete && !started_))) {
    ok = start() && write_all(partial_.data(), partial_.size());
    if (!ok) code = errno;
    partial_.clear();
  }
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

void catch_termination_signals() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(signal_number, nullptr, &old) != 0) continue;
    if (old.sa_handler == SIG_IGN) continue;  // nohup, or a background job: stay ignored
    struct sigaction action {};
    action.sa_handler = &on_termination_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(signal_number, &action, nullptr);
  }
}

int termination_signal() { return caught_signal; }

void die_of_termination_signal() {
  const int signal_number = caught_signal ? static_cast<int>(caught_signal) : SIGTERM;
  std::signal(signal_number, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal_number);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  std::raise(signal_number);
  ::_exit(128 + signal_number);
}

void set_safe_to_die(bool safe) { safe_to_die = safe ? 1 : 0; }

}  // namespace solwave::cli
