// Where a command writes a file (standard output, -o FILE, diff's --csv
// FILE): one layer for every command and every file, with these rules:
//
// - An output that is the same file as an input (the same device and inode:
//   a symlink, "./x" for "x", a hard link, or standard input redirected from
//   it) is refused before anything is opened for writing, as GNU sort -o
//   and gcc refuse it: "solwave: FILE: error: ... is also an input", and the
//   input is untouched. Standard output is held to the same rule when it is
//   a regular file (`solwave check d.deck >> d.deck`).
// - FILE is opened (without emptying it) and locked when the command starts:
//   a directory, a missing directory or a file held by another writer is
//   refused at once. It is emptied only when the first whole record is
//   ready, so a command that fails before (a bad deck, a diff of a run that
//   is not there) leaves an existing FILE as it was. The file keeps its
//   inode, mode and links: no temporary file renamed over it, which would
//   take the file from under another solwave holding its lock and break
//   -o /dev/stdout, a FIFO or a hard link.
// - A symbolic link is followed, as the shell's `>` follows it: a dangling
//   one makes its target, whose directory is checked when the command starts.
// - A regular FILE is locked with flock(LOCK_EX | LOCK_NB): a second solwave
//   writing the same file is refused ("another process is writing it"),
//   instead of two writers interleaving their records or leaving a hole of
//   NUL bytes. (A writer that takes no lock, a shell's redirection, is not
//   kept out; standard output, opened by the shell, is not locked.)
// - Only whole records stay in a regular file. Bytes are passed on up to the
//   last '\n' written, the rest when the next '\n' comes or at close(); a
//   write that fails part way (a full disk, a file size limit) is taken back
//   to the end of the last whole record (ftruncate), on -o FILE and on a
//   standard output that is a regular file. A pipe or a device cannot be
//   taken back: there a failed write may leave part of a record, which only
//   a reader that has gone (EPIPE) or a device (/dev/full takes nothing)
//   can cause.
// - Records::document: the whole output is one record (a figure, a page):
//   a failed write, or a command that fails after it began, leaves the file
//   empty rather than a figure cut short. write_record(): bytes that end
//   whole records of their own shape, line ends or not (a card of column
//   binary is 160 bytes).
//
// Termination signals, which end a command at a whole record, are in
// signals.hpp.
//
// The recipe for a command (plot, analyze, punch, diff):
//     OutputFile out(options.output, {options.input}, "the SVG");  // OutputFileError
//     write(out.file(), ...);                              // a FILE*, unbuffered
//     out.close(ok);                                       // throws OutputFileError
#pragma once

#include <atomic>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fortran_io/placed_error.hpp"

namespace solwave::command_io {

// A path as messages name an output: "<stdout>" for "-", else the path
// quoted (quoting/printable.hpp).
std::string output_name(const std::string& path);

// what() is the message; where() the file it is about, as output_name()
// gives it, for "solwave: WHERE: error: MESSAGE".
class OutputFileError : public fio::PlacedError {
 public:
  using PlacedError::PlacedError;
};

// What a whole record of the output is.
enum class Records {
  lines,     // a line, up to its '\n': a printout, a listing, a table, a deck of text
  document,  // the whole output: a figure, a page
};

class OutputFile {
 public:
  // path "-" is standard output. inputs are the paths the command reads
  // ("-": standard input); a path that cannot be examined is passed over
  // (its own open reports it). what names the output in messages
  // ("cannot write the printout: ...").
  OutputFile(const std::string& path, const std::vector<std::string>& inputs,
             std::string what = "the output", Records records = Records::lines);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // closes without reporting; call close() to see errors

  const std::string& name() const { return name_; }  // output_name(path)

  // An unbuffered FILE*: each fwrite reaches the file, up to its last '\n'.
  // A failed write does not fail the fwrite: it is remembered, error()
  // tells it at once and close() reports it. (glibc's fwrite on a stream
  // whose write fails reads past the end of the caller's bytes, writing the
  // rest one by one: so the stream's write never fails.)
  std::FILE* file() const { return file_; }

  // Writes bytes that end at the end of a record (after what file() was
  // given since its last '\n'), whatever bytes they hold: a card of a deck
  // on a binary medium. false after a failed write, which error() tells.
  bool write_record(std::string_view bytes);

  // The errno of the first write that failed, or 0. Safe to ask from any
  // thread while another writes (the printer's writer thread).
  int error() const { return error_.load(std::memory_order_relaxed); }

  // Writes what is left (a last line without '\n') and closes. complete
  // false: the command failed; a FILE nothing was written to is left as it
  // was (and a document begun is emptied). complete true: a FILE nothing
  // was written to is emptied (the command's output is empty). Throws
  // OutputFileError on a failed write.
  void close(bool complete);

  bool written() const { return started_; }
  // Whether the output is a device (/dev/null, a terminal), not a file, a
  // pipe or a socket.
  bool device() const { return device_; }

  // The stdio cookie's write: public for the C callback.
  long write_bytes(const char* data, std::size_t size);

 private:
  bool start();  // opens or empties a regular FILE before its first byte
  bool write_out(const char* data, std::size_t size, bool lines);
  void take_back_unfinished_record();
  bool failed();  // remembers errno; false

  std::string path_;
  std::string name_;
  std::string what_;
  Records records_;
  int fd_ = -1;
  bool owns_fd_ = false;
  bool regular_ = false;     // -o FILE, a regular file or one to make: locked, emptied here
  bool takes_back_ = false;  // a regular file, -o or standard output: ftruncate undoes
  bool device_ = false;
  bool started_ = false;
  std::FILE* file_ = nullptr;
  std::string partial_;         // a record whose '\n' has not come yet
  std::size_t unfinished_ = 0;  // bytes written since the end of the last whole record
  std::atomic<int> error_{0};   // the first failed write's errno
};

}  // namespace solwave::command_io
