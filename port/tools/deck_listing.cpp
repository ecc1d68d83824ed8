#include "tools/deck_listing.hpp"

#include <fmt/format.h>

namespace solwave::tools::detail {

namespace {

// The ruler of a card-punch or an editor of card images: a '+' every five
// columns, the tens digit every ten.
std::string ruler(std::size_t columns) {
  std::string text;
  for (std::size_t column = 1; column <= columns; ++column)
    text += column % 10 == 0  ? static_cast<char>('0' + column / 10 % 10)
            : column % 5 == 0 ? '+'
                              : '-';
  return text;
}

std::string value_text(const fio::FieldRead& read) {
  switch (read.type) {
    case fio::FieldRead::integer:
      return fmt::format("{}", static_cast<long long>(read.value));
    case fio::FieldRead::real:
      return fmt::format("{}", static_cast<float>(read.value));
    default:
      return fmt::format("{}", read.value);
  }
}

std::string heading(const Statement& statement, const std::vector<Card>& cards, int index) {
  std::string list = statement.list;
  if (list.empty()) {
    for (const Card& card : cards)
      if (card.statement == index)
        for (const fio::FieldRead& read : card.fields)
          list += (list.empty() ? "" : ",") + read.where.variable;
  }
  return fmt::format("READ {}{}{}   FORMAT {}", statement.label, list.empty() ? "" : ",", list,
                     statement.format);
}

void write_diagnostics(std::ostream& out, const std::vector<Diagnostic>& diagnostics, int card) {
  for (const Diagnostic& d : diagnostics)
    if (d.card == card)
      out << fmt::format("      {}: column {}: {}\n", d.error ? "error" : "warning", d.column,
                         d.message);
}

}  // namespace

std::string printable(const std::string& text) {
  std::string shown = text;
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return shown;
}

void write_listing(std::ostream& out, const std::string& name, fio::BlankMode blank,
                   bool card_images, const std::vector<Statement>& statements,
                   const std::vector<Card>& cards, const std::vector<Diagnostic>& diagnostics) {
  out << fmt::format(
      "{}: {}{}, blanks in numeric fields {}\n", name,
      cards.size() == 1 ? std::string("1 card") : fmt::format("{} cards", cards.size()),
      card_images ? " (80-byte card images)" : "",
      blank == fio::BlankMode::null ? "ignored (--blank null)" : "read as zeros (--blank zero)");
  int shown_statement = -2;
  for (const Card& card : cards) {
    if (card.statement != shown_statement) {
      shown_statement = card.statement;
      out << '\n'
          << (card.statement < 0 ? std::string("never read: after the program's STOP")
                                 : heading(statements.at(static_cast<std::size_t>(card.statement)),
                                           cards, card.statement))
          << '\n';
    }
    out << "      " << ruler(std::max<std::size_t>(80, card.text.size())) << '\n';
    out << fmt::format("{:>5} {}\n", card.number, printable(card.text));
    for (const fio::FieldRead& read : card.fields) {
      const std::string edit = read.edit.descriptor == 'I'
                                   ? fmt::format("I{}", read.edit.width)
                                   : fmt::format("F{}.{}", read.edit.width, read.edit.digits);
      out << fmt::format("      {:<9} {:<6} columns {:>2}-{:<2}  \"{}\"  {}\n", read.where.variable,
                         edit, read.where.first_column,
                         read.where.first_column + read.edit.width - 1, printable(read.where.text),
                         value_text(read));
    }
    if (card.fields.empty() && card.statement >= 0)
      out << "      (no item: a READ with an empty list still takes a card)\n";
    write_diagnostics(out, diagnostics, card.number);
  }
  // An error past the last card: the end of the deck.
  for (const Diagnostic& d : diagnostics)
    if (cards.empty() || d.card > cards.back().number) {
      out << fmt::format("\n{:>5} (end of the deck)\n", d.card);
      write_diagnostics(out, diagnostics, d.card);
      break;
    }
  int warnings = 0, errors = 0;
  for (const Diagnostic& d : diagnostics) (d.error ? errors : warnings) += 1;
  out << fmt::format("\n{} {}, {} {}\n", errors, errors == 1 ? "error" : "errors", warnings,
                     warnings == 1 ? "warning" : "warnings");
}

}  // namespace solwave::tools::detail
