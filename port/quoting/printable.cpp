#include "quoting/printable.hpp"

#include <fmt/format.h>

namespace solwave::quoting {
namespace {

void append_escaped(std::string& out, unsigned char byte) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += "\\x";
  out += kHex[byte >> 4];
  out += kHex[byte & 0xf];
}

}  // namespace

std::string printable(std::string_view text) {
  const std::string_view shown = text.substr(0, kShownBytes);
  std::string out;
  out.reserve(shown.size() + 24);
  for (char c : shown) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f && c != '\\') out += c;
    else append_escaped(out, byte);
  }
  if (shown.size() < text.size()) out += fmt::format("... ({} bytes)", text.size());
  return out;
}

std::string without_controls(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) append_escaped(out, byte);
    else out += c;
  }
  return out;
}

}  // namespace solwave::quoting
