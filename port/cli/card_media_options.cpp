#include "cli/card_media_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/choice.hpp"
#include "fortran_io/card_reader.hpp"
#include "tools/punch.hpp"
#include "tools/unread_cards.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::diagnose;

namespace {

// The deck's medium, open while the command reads it.
struct OpenMedium {
  std::unique_ptr<cards::CardDecoder> decoder;
  std::unique_ptr<std::istream> stream;
};
OpenMedium& open_medium() {
  static OpenMedium medium;
  return medium;
}

cards::Format& punch_format() {
  static cards::Format format = cards::Format::text;
  return format;
}

std::vector<std::pair<std::string, cards::Format>> format_choices(bool with_auto) {
  std::vector<std::pair<std::string, cards::Format>> choices;
  for (cards::Format format :
       {cards::Format::automatic, cards::Format::text, cards::Format::image, cards::Format::ebcdic,
        cards::Format::column_binary, cards::Format::simh_cbn, cards::Format::simh_bcd})
    if (with_auto || format != cards::Format::automatic)
      choices.emplace_back(cards::format_option(format), format);
  return choices;
}

std::vector<std::pair<std::string, cards::Keypunch>> keypunch_choices() {
  std::vector<std::pair<std::string, cards::Keypunch>> choices;
  for (cards::Keypunch keypunch : cards::kKeypunches)
    choices.emplace_back(cards::keypunch_option(keypunch), keypunch);
  return choices;
}

void add_keypunch_option(CLI::App& command) {
  add_choice<cards::Keypunch>(command, "--keypunch", card_media_choice().keypunch,
                              keypunch_choices(),
                              "the keypunch whose codes the punches are read (or punched) with: "
                              "the IBM 029 (default) or the 026 with the FORTRAN or the "
                              "commercial keyboard");
}

}  // namespace

CardMediaChoice& card_media_choice() {
  static CardMediaChoice choice;
  return choice;
}

void add_card_media_options(CLI::App& command) {
  add_choice<cards::Format>(command, "--cards", card_media_choice().format, format_choices(true),
                            "the deck's medium: auto (default: told by its first card), text, "
                            "80-byte ASCII card images, EBCDIC card images, SIMH column binary, "
                            "SIMH CBN or SIMH BCD");
  add_keypunch_option(command);
}

void add_card_punch_options(CLI::App& punch) {
  add_choice<cards::Format>(punch, "--cards", punch_format(), format_choices(false),
                            "the medium to write the deck on (default text)");
  add_keypunch_option(punch);
}

std::istream& card_media_stream(DeckInput& deck) {
  OpenMedium& medium = open_medium();
  const CardMediaChoice& choice = card_media_choice();
  const std::string name = deck.name();
  const cards::Keypunch keypunch = choice.keypunch;
  auto note = [name, keypunch](cards::Format format) {
    if (format == cards::Format::text) return;
    diagnose("{}: note: read as {}{} (--cards {})", name, cards::format_name(format),
             cards::carries_punches(format)
                 ? fmt::format(", the punches with {}'s codes", cards::keypunch_name(keypunch))
                 : std::string(),
             cards::format_option(format));
  };
  medium.decoder = std::make_unique<cards::CardDecoder>(deck.stream(), deck.name(), choice.format,
                                                        choice.keypunch, note);
  medium.stream = std::make_unique<std::istream>(medium.decoder.get());
  medium.stream->exceptions(std::ios::badbit);  // a bad record is thrown, not taken for the end
  return *medium.stream;
}

std::string explain_card_error(const fio::DeckError& error) {
  const cards::CardDecoder* decoder = open_medium().decoder.get();
  std::string text = error.what();
  if (!decoder || !cards::carries_punches(decoder->format())) return text;
  const cards::CardPunches* punches = decoder->punches_of_card(error.card());
  if (!punches || error.column() < 1 || error.column() > cards::kColumns) return text;
  const cards::Punches p = (*punches)[static_cast<std::size_t>(error.column()) - 1];
  const std::string others = cards::other_readings(decoder->keypunch(), p);
  if (others.empty()) return text;
  const std::optional<char> mine = cards::character(decoder->keypunch(), p);
  return fmt::format("{}; column {} is punched {}, '{}' on {}{}", text, error.column(),
                     cards::punch_names(p), mine.value_or('?'),
                     cards::keypunch_name(decoder->keypunch()), others);
}

namespace {

// Collects a line, then writes it with the punches of its column.
class AnnotatingBuffer : public std::streambuf {
 public:
  explicit AnnotatingBuffer(std::ostream& to) : to_(to) {}

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    if (c != '\n') {
      line_ += static_cast<char>(c);
      return c;
    }
    to_ << annotate(line_) << '\n';
    line_.clear();
    return c;
  }
  int sync() override {
    to_.flush();
    return 0;
  }

 private:
  static std::string annotate(const std::string& line) {
    const cards::CardDecoder* decoder = open_medium().decoder.get();
    if (!decoder) return line;
    // A card never read is warned of alike by every command, its punches
    // unsaid (tools/unread_cards.hpp).
    if (line.find(" is never read: ") != std::string::npos) return line;
    std::size_t kind = line.find(": warning: ");
    if (kind == std::string::npos) kind = line.find(": error: ");
    if (kind == std::string::npos) return line;
    // "...:CARD:COLUMN" before it
    const std::size_t column_colon = line.rfind(':', kind - 1);
    if (column_colon == std::string::npos || column_colon == 0) return line;
    const std::size_t card_colon = line.rfind(':', column_colon - 1);
    if (card_colon == std::string::npos) return line;
    int card = 0, column = 0;
    try {
      card = std::stoi(line.substr(card_colon + 1, column_colon - card_colon - 1));
      column = std::stoi(line.substr(column_colon + 1, kind - column_colon - 1));
    } catch (const std::exception&) {
      return line;
    }
    const cards::CardPunches* punches = decoder->punches_of_card(card);
    if (!punches || column < 1 || column > cards::kColumns) return line;
    // The field's columns when the message names them ("in columns 1-10").
    int first = column, last = column;
    if (const std::size_t at = line.find(" in columns ", kind); at != std::string::npos) {
      int a = 0, b = 0;
      if (std::sscanf(line.c_str() + at, " in columns %d-%d", &a, &b) == 2 && a >= 1 && a <= b &&
          b <= cards::kColumns)
        first = a, last = b;
    }
    std::string names;
    for (int c = first; c <= last; ++c) {
      const cards::Punches p = (*punches)[static_cast<std::size_t>(c) - 1];
      names += fmt::format("{}{}", c == first ? "" : " ", p == 0 ? "blank" : cards::punch_names(p));
    }
    if (first == last) return fmt::format("{} [column {} is punched {}]", line, first, names);
    return fmt::format("{} [columns {}-{} are punched {}]", line, first, last, names);
  }

  std::ostream& to_;
  std::string line_;
};

}  // namespace

std::ostream& card_media_annotated(std::ostream& to) {
  static AnnotatingBuffer buffer(to);
  static std::ostream stream(&buffer);
  return stream;
}

void warn_of_cards_after_stop(fio::CardReader& cards) {
  try {
    for (const tools::UnreadCardWarning& warning : tools::read_unread_cards(cards))
      diagnose("{}:{}:{}: warning: {}", cards.deck_name(), warning.card, warning.column,
               warning.message);
  } catch (const DeckReadError&) {
  }
}

std::vector<std::string> punch_media(const std::string& text_deck, const std::string& name) {
  const cards::Format format = punch_format();
  std::vector<std::string> out;
  if (format == cards::Format::text) {
    for (std::size_t start = 0; start < text_deck.size();) {
      const std::size_t end = std::min(text_deck.find('\n', start), text_deck.size() - 1) + 1;
      out.push_back(text_deck.substr(start, end - start));
      start = end;
    }
    return out;
  }
  std::istringstream in(text_deck);
  fio::CardReader reader(in, name, fio::BlankMode::null);
  try {
    while (std::optional<std::string> card = reader.next_card())
      out.push_back(cards::encode_card(format, card_media_choice().keypunch, *card, name,
                                       reader.cards_read()));
  } catch (const fio::DeckError& error) {
    throw tools::PunchError(fmt::format("{}:{}:{}", error.deck(), error.card(), error.column()),
                            error.message());
  }
  return out;
}

}  // namespace solwave::cli
