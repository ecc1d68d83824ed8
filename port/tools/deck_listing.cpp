#include "tools/deck_listing.hpp"

#include <fmt/format.h>

#include "tools/unread_cards.hpp"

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
    case fio::FieldRead::integer: return fmt::format("{}", static_cast<long long>(read.value));
    case fio::FieldRead::real: return fmt::format("{}", static_cast<float>(read.value));
    default: return fmt::format("{}", read.value);
  }
}

// "READ 1002,DT,EPS,ITEPS,KMAX,IPRINT": the list is the statement's own
// (the implied DO of READ 1004), else the names of the fields read.
std::string heading(const Statement& statement, const std::string& fields) {
  const std::string& list = statement.list.empty() ? fields : statement.list;
  return fmt::format("READ {}{}{}   FORMAT {}", statement.label, list.empty() ? "" : ",", list,
                     statement.format);
}

void write_diagnostic(std::ostream& out, const Diagnostic& d) {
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

std::size_t write_listing(std::ostream& out, const std::string& name, fio::BlankMode blank,
                          bool card_images, const std::vector<Statement>& statements,
                          const std::vector<Card>& cards,
                          const std::vector<Diagnostic>& diagnostics) {
  std::size_t visits = 0;
  // Each statement's field names, from one pass over the cards.
  std::vector<std::string> fields(statements.size());
  for (const Card& card : cards) {
    ++visits;
    if (card.statement < 0) continue;
    std::string& list = fields.at(static_cast<std::size_t>(card.statement));
    for (const fio::FieldRead& read : card.fields) {
      ++visits;
      list += (list.empty() ? "" : ",") + read.where.variable;
    }
  }
  out << fmt::format("{}: {}{}, blanks in numeric fields {}\n", name,
                     cards.size() == 1 ? std::string("1 card")
                                       : fmt::format("{} cards", cards.size()),
                     card_images ? " (80-byte card images)" : "",
                     blank == fio::BlankMode::null ? "ignored (--blank null)"
                                                   : "read as zeros (--blank zero)");
  std::size_t next = 0;  // the first diagnostic not yet listed; they are sorted by card
  int shown_statement = -2;
  for (const Card& card : cards) {
    ++visits;
    if (card.statement != shown_statement) {
      shown_statement = card.statement;
      ++visits;
      out << '\n'
          << (card.statement < 0 ? std::string("never read: after the program's STOP")
                                 : heading(statements.at(static_cast<std::size_t>(card.statement)),
                                           fields.at(static_cast<std::size_t>(card.statement))))
          << '\n';
    }
    out << "      " << ruler(std::max<std::size_t>(80, card.text.size())) << '\n';
    out << fmt::format("{:>5} {}\n", card.number, printable(card.text));
    for (const fio::FieldRead& read : card.fields) {
      ++visits;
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
    for (; next < diagnostics.size() && diagnostics[next].card <= card.number; ++next) {
      ++visits;
      if (diagnostics[next].card == card.number) write_diagnostic(out, diagnostics[next]);
    }
  }
  // Past the last card: the end of the deck, or a card that cannot be decoded.
  if (next < diagnostics.size()) {
    const bool end = ends_the_deck(diagnostics[next].message);
    out << fmt::format("\n{:>5} ({})\n", diagnostics[next].card,
                       end ? "end of the deck" : "not a card that can be decoded");
    const int card = diagnostics[next].card;
    for (; next < diagnostics.size() && diagnostics[next].card == card; ++next) {
      ++visits;
      write_diagnostic(out, diagnostics[next]);
    }
  }
  int warnings = 0, errors = 0;
  for (const Diagnostic& d : diagnostics) {
    ++visits;
    (d.error ? errors : warnings) += 1;
  }
  out << fmt::format("\n{} {}, {} {}\n", errors, errors == 1 ? "error" : "errors", warnings,
                     warnings == 1 ? "warning" : "warnings");
  return visits;
}

}  // namespace solwave::tools::detail
