#include "command_io/output_stream.hpp"

#include <array>
#include <cstdio>
#include <streambuf>
#include <utility>

#include "command_io/diagnostics.hpp"

namespace solwave::command_io {

class OutputStream::Buffer : public std::streambuf {
 public:
  Buffer(OutputFile& file, std::string heading) : file_(file), heading_(std::move(heading)) {
    setp(data_.data(), data_.data() + data_.size());
  }
  // Writes the heading alone, when nothing else came.
  void write_heading() {
    if (!heading_.empty()) put(nullptr, 0, true);
  }

 protected:
  int_type overflow(int_type c) override {
    sync();
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    return c;
  }
  int sync() override {
    put(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(data_.data(), data_.data() + data_.size());
    return 0;
  }

 private:
  // The heading goes with the first byte, or alone when forced.
  void put(const char* data, std::size_t size, bool force = false) {
    if (size == 0 && !force) return;
    if (!heading_.empty()) {
      std::fwrite(heading_.data(), 1, heading_.size(), file_.file());
      heading_.clear();
    }
    // A failed write is the file's to tell (OutputFile::error, close).
    if (size > 0) std::fwrite(data, 1, size, file_.file());
  }

  OutputFile& file_;
  std::string heading_;
  std::array<char, 1 << 16> data_;
};

OutputStream::OutputStream(OutputFile& file, std::string heading)
    : std::ostream(nullptr),
      file_(file),
      buffer_(std::make_unique<Buffer>(file, std::move(heading))) {
  rdbuf(buffer_.get());
  if (file.name() == "<stdout>") flush_before_messages(this);
}

OutputStream::~OutputStream() {
  if (file_.name() == "<stdout>") flush_before_messages(nullptr);
}

void OutputStream::close(bool complete) {
  flush();
  if (complete) buffer_->write_heading();
  if (file_.name() == "<stdout>") flush_before_messages(nullptr);
  file_.close(complete);
}

}  // namespace solwave::command_io
