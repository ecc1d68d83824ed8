#include "tools/card_text_checks.hpp"

#include <fmt/format.h>

#include <string_view>

#include "program/facts.hpp"

namespace solwave::tools {

void check_card_text(int number, const std::string& text, std::vector<detail::Diagnostic>& out) {
  constexpr int kCardColumns = program::kCardColumns;
  const auto warn = [&](int column, std::string message) {
    out.push_back(detail::Diagnostic{number, column, false, std::move(message)});
  };
  bool tab = false, control = false, non_ascii = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int column = static_cast<int>(i) + 1;
    if (c == '\t' && !tab) {
      tab = true;
      warn(column, fmt::format("a tab in column {}: it is one column, not blanks to a tab stop, "
                               "and no number; punch blanks",
                               column));
    } else if ((c < 0x20 || c == 0x7f) && c != '\t' && !control) {
      control = true;
      warn(column,
           fmt::format("control character {:#04x} in column {}: a card has none", c, column));
    } else if (c >= 0x80 && !non_ascii) {
      non_ascii = true;
      warn(column, fmt::format("byte {:#04x} in column {} is not ASCII: a card punch has no such "
                               "character, and a UTF-8 character takes more than one column",
                               c, column));
    }
  }
  if (text.size() > static_cast<std::size_t>(kCardColumns)) {
    const std::string_view past(text.data() + kCardColumns, text.size() - kCardColumns);
    const std::size_t first = past.find_first_not_of(' ');
    if (first != std::string_view::npos)
      warn(kCardColumns + 1 + static_cast<int>(first),
           fmt::format("the card goes on past column 80 (to column {}): a card has 80 "
                       "columns and no FORMAT reads beyond them",
                       text.size()));
  }
}

}  // namespace solwave::tools
