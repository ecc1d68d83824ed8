// An std::ostream over an OutputFile, for the commands whose writers take a
// stream (check's listing, diff's report and CSV): buffered, its bytes
// reaching the file through the output layer's rules (output_file.hpp).
// On standard output it is flushed before each message, so that the
// listing and the warnings about it come in order.
#pragma once

#include <memory>
#include <ostream>
#include <string>

#include "command_io/output_file.hpp"

namespace solwave::command_io {

class OutputStream : public std::ostream {
 public:
  // heading: a first line written with the first byte of output, or alone
  // when the stream is closed complete with nothing written (a CSV's
  // header), so that a command that fails first leaves FILE as it was.
  explicit OutputStream(OutputFile& file, std::string heading = {});
  OutputStream(const OutputStream&) = delete;
  OutputStream& operator=(const OutputStream&) = delete;
  ~OutputStream() override;

  // Writes what is buffered and closes the file (OutputFile::close).
  void close(bool complete);

 private:
  class Buffer;
  OutputFile& file_;
  std::unique_ptr<Buffer> buffer_;
};

}  // namespace solwave::command_io
