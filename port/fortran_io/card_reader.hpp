// The card reader: a deck as a sequence of 80-column cards, and the
// formatted input statements (READ fmt, list) that consume them.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <string_view>

#include "dialect.hpp"
#include "edit_input.hpp"
#include "format.hpp"

namespace solwave::fio {

// Reads one card (one line of the deck) at a time, on demand, so that the
// printout of earlier runs is complete before a bad card is met.
class CardReader {
 public:
  CardReader(std::istream& in, std::string deck_name, BlankMode blank_mode);

  // The next card without its line end, or nullopt at the end of the deck.
  std::optional<std::string> next_card();
  int cards_read() const { return cards_read_; }  // number of the last card read
  const std::string& deck_name() const { return deck_name_; }
  BlankMode blank_mode() const { return blank_mode_; }

 private:
  std::istream* in_;
  std::string deck_name_;
  BlankMode blank_mode_;
  int cards_read_ = 0;
};

// Where the last item of a READ came from: for messages and for the faults
// a value causes later (IPRINT = 0 at the MOD).
struct FieldLocation {
  int card = 0;
  int first_column = 0;  // 1-based
  int last_column = 0;   // 1-based, inclusive
  std::string text;      // the field as punched
  std::string variable;  // the name it was read into
};

// One READ statement: construct, get() each item of the list in order, then
// end(). Every READ consumes at least one card, even with an empty list.
// Errors throw DeckError naming card, columns, field text, variable, FORMAT.
class ReadStatement : private FormatContext {
 public:
  // label is the FORMAT's label as the message should cite it, e.g. "1002".
  ReadStatement(CardReader& reader, const Format& format, std::string_view label);
  void get(int& value, std::string_view variable);
  void get(float& value, std::string_view variable);
  void get(double& value, std::string_view variable);
  void end();
  const FieldLocation& last_field() const { return last_field_; }

 private:
  void literal(std::string_view text) override;
  void skip(int n) override;
  void next_record() override;
  std::string_view take_field(const DataEdit& edit, std::string_view variable);
  DataEdit next_edit(char descriptor, const char* item, std::string_view variable);
  void fetch_card();
  [[noreturn]] void bad_field(const char* what, const InputConversionError& error) const;
  std::string format_citation() const;  // "FORMAT 1001 (16I5)"

  CardReader& reader_;
  FormatCursor cursor_;
  const Format& format_;
  std::string label_;
  std::string card_;
  std::size_t column_ = 0;  // 0-based position of the next field
  bool have_card_ = false;
  bool ended_ = false;
  std::string_view variable_;  // the item being read, for messages
  FieldLocation last_field_;
};

}  // namespace solwave::fio
