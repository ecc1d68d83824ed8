// Where a command's primary output goes (standard output, or -o FILE), one
// layer for every command, with these rules:
//
// - An output that is the same file as an input (the same device and inode:
//   a symlink, "./x" for "x", a hard link, or standard input redirected from
//   it) is refused before anything is opened for writing, as GNU sort -o
//   and gcc refuse it: "solwave: FILE: error: ... is also an input", and the
//   input is untouched.
// - FILE is opened (without emptying it) and locked when the command starts:
//   a directory, a missing directory or a file held by another writer is
//   refused at once. It is emptied only when the first byte of output is
//   ready, so a command that prints nothing (a bad deck) leaves an existing
//   FILE as it was. Overwriting is the Unix convention and the documented
//   behaviour; the file keeps its inode, mode and links (no temporary file
//   and rename, which would break -o /dev/stdout, a FIFO or a hard link).
// - A regular FILE is locked with flock(LOCK_EX | LOCK_NB): a second solwave
//   writing the same file is refused ("another process is writing it"),
//   instead of two writers interleaving their records or leaving a hole of
//   NUL bytes. (A writer that takes no lock is not kept out.)
// - Only whole records reach the file: bytes are passed on up to the last
//   '\n' written, the rest when the next '\n' comes or at close(). So a
//   printout cut by a signal or a full disk ends with a whole record.
//
// Signals: catch_termination_signals() makes SIGINT, SIGTERM and SIGHUP
// (those not ignored when the command started) only set a flag; the command
// polls termination_signal() between records, writes out everything printed
// so far, closes its output and calls die_of_termination_signal(), which
// re-raises the signal with its default action, so that the shell sees the
// signal's conventional status (130, 143, 129). While the command waits for
// input with every record already written (set_safe_to_die(true)), a signal
// ends it at once the same way.
//
// The recipe for a command (plot, analyze, punch, diff):
//     OutputFile out(options.output, {options.input}, "the SVG");  // OutputFileError
//     write(out.file(), ...);                              // a FILE*, unbuffered
//     out.close(ok);                                       // throws OutputFileError
#pragma once

#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "fortran_io/placed_error.hpp"

namespace solwave::cli {

// what() is the message; where() the file it is about ("<stdout>" or the
// path), for "solwave: WHERE: error: MESSAGE".
class OutputFileError : public fio::PlacedError {
 public:
  using PlacedError::PlacedError;
};

class OutputFile {
 public:
  // path "-" is standard output. inputs are the paths the command reads
  // ("-": standard input); a path that cannot be examined is passed over
  // (its own open reports it). what names the output in messages
  // ("cannot write the printout: ...").
  OutputFile(const std::string& path, const std::vector<std::string>& inputs,
             std::string what = "the output");
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // closes without reporting; call close() to see errors

  const std::string& name() const { return name_; }  // "<stdout>" or the path

  // An unbuffered FILE*: each fwrite reaches the file, up to its last '\n'.
  // A failed write does not fail the fwrite: it is remembered, error()
  // tells it at once and close() reports it. (glibc's fwrite on a stream
  // whose write fails reads past the end of the caller's bytes, writing the
  // rest one by one: so the stream's write never fails.)
  std::FILE* file() const { return file_; }

  // The errno of the first write that failed, or 0. Safe to ask from any
  // thread while another writes (the printer's writer thread).
  int error() const { return error_.load(std::memory_order_relaxed); }

  // Writes what is left (a last line without '\n') and closes. complete
  // false: the command failed; a FILE nothing was written to is left as it
  // was. complete true: a FILE nothing was written to is emptied (the
  // command's output is empty). Throws OutputFileError on a failed write.
  void close(bool complete);

  bool written() const { return started_; }
  // Whether the output is a device (/dev/null, a terminal), not a file, a
  // pipe or a socket.
  bool device() const { return device_; }

  // The stdio cookie's write: public for the C callback.
  long write_bytes(const char* data, std::size_t size);

 private:
  bool start();  // empties a regular FILE before its first byte
  bool write_all(const char* data, std::size_t size);

  std::string name_;
  std::string what_;
  int fd_ = -1;
  bool owns_fd_ = false;
  bool regular_ = false;
  bool device_ = false;
  bool started_ = false;
  std::FILE* file_ = nullptr;
  std::string partial_;        // a record whose '\n' has not come yet
  std::atomic<int> error_{0};  // the first failed write's errno
};

// SIGINT, SIGTERM, SIGHUP set a flag instead of ending the command.
void catch_termination_signals();
// The signal caught, or 0.
int termination_signal();
// Ends the process by the signal caught, with its default action.
[[noreturn]] void die_of_termination_signal();
// Whether a signal may end the command at once: everything printed is out.
void set_safe_to_die(bool safe);

}  // namespace solwave::cli
