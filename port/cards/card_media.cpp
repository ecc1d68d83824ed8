// The media decoders and encoders. The record layouts are SIMH's
// (sim_card.c, whose formats these are); every check here is stricter than
// SIMH's, which reads a bad record as a card in error without saying why.
#include "cards/card_media.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "cards/option_words.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/format.hpp"
#include "program/facts.hpp"

namespace solwave::cards {

namespace {

constexpr std::size_t kBinaryRecord = 160;  // column-binary and CBN: two bytes a column
constexpr std::uint8_t kRecordMark = 0x80;  // CBN and BCD: a card's first byte
constexpr std::uint8_t kParityBit = 0x40;

std::string hex_byte(int byte) { return fmt::format("0x{:02x}", byte & 0xff); }

// The program's first READ: READ 1003,MASS,G,ALPHA,DX,T0 with FORMAT 1003
// (8F10.5). A deck whose first card it reads is taken for text.
bool reads_as_first_card(std::string_view card, fio::BlankMode blank) {
  std::istringstream in{std::string(card)};
  fio::CardReader reader(in, "deck", blank);
  static const fio::Format format(program::kFormat1003);
  try {
    fio::ReadStatement read(reader, format, "1003");
    float value = 0;
    for (const char* name : {"MASS", "G", "ALPHA", "DX", "T0"}) read.get(value, name);
    read.end();
    return true;
  } catch (const fio::DeckError&) {
    return false;
  }
}

// The text card: at most 80 columns, blanks past them dropped.
std::string card_columns(std::string_view card, const std::string& deck, int card_number) {
  if (card.size() > static_cast<std::size_t>(kColumns)) {
    const std::size_t extra = card.find_first_not_of(' ', kColumns);
    if (extra != std::string_view::npos)
      throw fio::DeckError(deck, card_number, static_cast<int>(extra) + 1,
                           fmt::format("'{}' in column {}: a card has 80 columns",
                                       fio::printable(card.substr(extra, 1)), extra + 1));
    card = card.substr(0, kColumns);
  }
  std::string columns(card);
  columns.resize(kColumns, ' ');
  return columns;
}

}  // namespace

namespace {

constexpr std::size_t kText = 1;  // the row of Format::text
constexpr OptionWords<Format> kFormatWords[] = {
    {Format::automatic, "auto", "cards of any format"},
    {Format::text, "text", "text cards"},
    {Format::image, "image", "80-byte ASCII card images"},
    {Format::ebcdic, "ebcdic", "80-byte EBCDIC card images (code page 037)"},
    {Format::column_binary, "column-binary", "SIMH column-binary cards (160 bytes a card)"},
    {Format::simh_cbn, "simh-cbn", "SIMH CBN cards (160 six-bit bytes a card, odd parity)"},
    {Format::simh_bcd, "simh-bcd", "SIMH BCD cards (six-bit BCD, even parity)"},
};

}  // namespace

const char* format_option(Format format) { return words_of(kFormatWords, format, kText).option; }
const char* format_name(Format format) { return words_of(kFormatWords, format, kText).name; }

bool carries_punches(Format format) {
  return format == Format::column_binary || format == Format::simh_cbn ||
         format == Format::simh_bcd;
}

namespace {

// Whether the head has the shape of a medium's first card.
bool looks_like(Format format, std::string_view head, bool at_end) {
  auto byte = [&head](std::size_t i) { return static_cast<std::uint8_t>(head[i]); };
  const bool marked = !head.empty() && (byte(0) & kRecordMark);
  switch (format) {
    case Format::simh_cbn: {
      // 160 bytes of odd parity, the mark on the first only, then the next
      // card's mark or the end of the deck.
      bool cbn = marked && head.size() >= kBinaryRecord && (head.size() > kBinaryRecord || at_end);
      for (std::size_t i = 0; cbn && i < kBinaryRecord; ++i)
        cbn = odd_parity(byte(i)) && (i == 0 || !(byte(i) & kRecordMark));
      return cbn && (head.size() == kBinaryRecord || (byte(kBinaryRecord) & kRecordMark));
    }
    case Format::simh_bcd: {
      // Up to 80 bytes of even parity up to the next mark or the end.
      if (!marked) return false;
      std::size_t size = 1;
      while (size < head.size() && !(byte(size) & kRecordMark)) ++size;
      bool bcd = size <= static_cast<std::size_t>(kColumns) && (size < head.size() || at_end);
      for (std::size_t i = 0; bcd && i < size; ++i) bcd = !odd_parity(byte(i));
      return bcd;
    }
    case Format::column_binary: {
      // The low half of every first byte of a column is zero.
      bool binary = head.size() >= kBinaryRecord && (head.size() > kBinaryRecord || at_end);
      for (std::size_t i = 0; binary && i < kBinaryRecord; i += 2) binary = (byte(i) & 0x0f) == 0;
      return binary;
    }
    case Format::ebcdic: {
      // 80 bytes, some of them above 0x7f (code page 037's digits and
      // capitals are 0xc1 to 0xf9), nearly all of them characters of code
      // page 037: a stray control byte (0x15, EBCDIC's new line) is then
      // named by the decoder, where text would read 0x40 as '@'. A line of
      // text has blanks (0x20) and digits (0x30 to 0x39), none of which
      // code page 037 has characters for.
      if (head.size() < static_cast<std::size_t>(kColumns)) return false;
      int characters = 0;
      bool high = false;
      for (std::size_t i = 0; i < static_cast<std::size_t>(kColumns); ++i) {
        characters += cp037_character(byte(i)).has_value();
        high = high || byte(i) >= 0x80;
      }
      return high && characters >= kColumns - kColumns / 8;
    }
    default: return false;
  }
}

// The first card of the head read as the medium, or none if it is bad.
std::optional<std::string> first_card_as(Format format, std::string_view head, Keypunch keypunch) {
  std::istringstream in{std::string(head)};
  CardDecoder decoder(in, "deck", format, keypunch);
  std::istream cards(&decoder);
  cards.exceptions(std::ios::badbit);
  std::string card;
  try {
    std::getline(cards, card);
  } catch (const fio::DeckError&) {
    return std::nullopt;
  }
  return card;
}

}  // namespace

Format detect_format(std::string_view head, bool at_end, Keypunch keypunch) {
  const std::string_view first_card = head.substr(0, head.find_first_of("\r\n"));
  if (reads_as_first_card(first_card, fio::BlankMode::null) ||
      reads_as_first_card(first_card, fio::BlankMode::zero))
    return Format::text;
  // Of the media the head has the shape of, the first whose first card is
  // the program's; else the first of them (whose error then says why).
  std::optional<Format> shaped;
  for (Format format :
       {Format::simh_cbn, Format::simh_bcd, Format::column_binary, Format::ebcdic}) {
    if (!looks_like(format, head, at_end)) continue;
    if (!shaped) shaped = format;
    const std::optional<std::string> card = first_card_as(format, head, keypunch);
    if (card && (reads_as_first_card(*card, fio::BlankMode::null) ||
                 reads_as_first_card(*card, fio::BlankMode::zero)))
      return format;
  }
  return shaped.value_or(Format::text);
}

CardDecoder::CardDecoder(std::istream& source, std::string deck_name, Format format,
                         Keypunch keypunch, std::function<void(Format)> on_detected)
    : source_(source.rdbuf()),
      deck_(std::move(deck_name)),
      format_(format),
      keypunch_(keypunch),
      on_detected_(std::move(on_detected)) {}

// On the first read, not in the constructor: so that a deck that cannot be
// read fails where its first card is read, as a text deck does.
void CardDecoder::detect() {
  const int first = source_->sgetc();
  bool at_end = first == traits_type::eof();
  const bool marked = !at_end && (first & kRecordMark);
  while (!at_end && head_.size() < kBinaryRecord + 1) {
    const int c = source_->sbumpc();
    head_ += static_cast<char>(c);
    if (!marked && (c == '\n' || c == '\r')) break;
    at_end = source_->sgetc() == traits_type::eof();
  }
  // Zeros would be taken for blank column-binary cards: /dev/zero would be
  // an endless deck of them. No deck of this program begins with a blank
  // card (its first holds MASS, DX and T0, which a run divides by).
  if (head_.size() >= kBinaryRecord && head_.find_first_not_of('\0') >= kBinaryRecord)
    throw fio::DeckError(
        deck_, 1, 1,
        "the deck begins with 160 zero bytes: not a card of a deck (as column binary they are a "
        "blank card, and no deck of this program begins with one: its first card holds MASS, DX "
        "and T0); --cards column-binary reads them as blank cards");
  format_ = detect_format(head_, at_end, keypunch_);
  if (on_detected_) on_detected_(format_);
}

int CardDecoder::next_byte() {
  if (head_next_ < head_.size()) return static_cast<unsigned char>(head_[head_next_++]);
  return source_->sbumpc();
}

int CardDecoder::peek_byte() {
  if (head_next_ < head_.size()) return static_cast<unsigned char>(head_[head_next_]);
  return source_->sgetc();
}

void CardDecoder::fail(int column, const std::string& message) const {
  throw fio::DeckError(deck_, card_number_, column, message);
}

void CardDecoder::read_record(std::size_t size, std::string& record, const char* what) {
  record.clear();
  while (record.size() < size) {
    const int c = next_byte();
    if (c == traits_type::eof()) break;
    record += static_cast<char>(c);
  }
  if (!record.empty() && record.size() < size)
    fail(static_cast<int>(record.size()) / (size == kBinaryRecord ? 2 : 1) + 1,
         fmt::format("the deck ends inside the card: a record of {} byte{}, where {} have {}",
                     record.size(), record.size() == 1 ? "" : "s", what, size));
}

char CardDecoder::punched_character(Punches punches, int column) const {
  if (const std::optional<char> c = character(keypunch_, punches)) return *c;
  std::string others = other_readings(keypunch_, punches);
  if (others.empty()) others = ", nor has any other keypunch table";
  fail(column, fmt::format("column {} is punched {}, which {} has no character for{}", column,
                           punch_names(punches), keypunch_name(keypunch_), others));
}

void CardDecoder::remember(const CardPunches& punches) {
  recent_.emplace_back(card_number_, punches);
  if (recent_.size() > kRemembered) recent_.pop_front();
}

const CardPunches* CardDecoder::punches_of_card(int card) const {
  for (const auto& [number, punches] : recent_)
    if (number == card) return &punches;
  return nullptr;
}

bool CardDecoder::decode_card() {
  std::string record;
  CardPunches punches{};
  card_.clear();
  switch (format_) {
    case Format::automatic:
    case Format::text: return false;  // underflow passes text through
    case Format::image:
    case Format::ebcdic: {
      if (peek_byte() == traits_type::eof()) return false;
      ++card_number_;
      read_record(kColumns, record,
                  format_ == Format::image ? "80-byte card images" : "EBCDIC card images");
      for (int column = 1; column <= kColumns; ++column) {
        const auto byte = static_cast<std::uint8_t>(record[column - 1]);
        if (format_ == Format::image) {
          if (byte == '\n' || byte == '\r')
            fail(column, fmt::format("a line end ({}) in column {} of an 80-byte card image: "
                                     "is the deck text? (--cards text)",
                                     hex_byte(byte), column));
          card_ += static_cast<char>(byte);
          continue;
        }
        punches[column - 1] = ebcdic_card_code(byte);
        const std::optional<char> c = cp037_character(byte);
        if (!c) {
          const Punches code = ebcdic_card_code(byte);
          std::string readings;
          for (Keypunch keypunch : kKeypunches)
            if (const std::optional<char> k = character(keypunch, code))
              readings += fmt::format("{} '{}' on {}", readings.empty() ? "; it reads" : ",", *k,
                                      keypunch_name(keypunch));
          fail(column, fmt::format("EBCDIC byte {} in column {} (card code {}) is no character "
                                   "of a deck: code page 037 has no ASCII character for it{}",
                                   hex_byte(byte), column, punch_names(code), readings));
        }
        card_ += *c;
      }
      break;
    }
    case Format::column_binary: {
      if (peek_byte() == traits_type::eof()) return false;
      ++card_number_;
      read_record(kBinaryRecord, record, "column-binary cards");
      for (int column = 1; column <= kColumns; ++column) {
        const auto high = static_cast<std::uint8_t>(record[2 * column - 2]);
        const auto low = static_cast<std::uint8_t>(record[2 * column - 1]);
        if (high & 0x0f)
          fail(column, fmt::format("byte {} of the card ({}, column {}) has bits in its low half, "
                                   "where column binary has none: not a column-binary deck?",
                                   2 * column - 1, hex_byte(high), column));
        punches[column - 1] = static_cast<Punches>((high >> 4) | (low << 4));
      }
      break;
    }
    case Format::simh_cbn: {
      if (peek_byte() == traits_type::eof()) return false;
      ++card_number_;
      for (std::size_t i = 0; i < kBinaryRecord; ++i) {
        const int c = peek_byte();
        const int column = static_cast<int>(i / 2) + 1;
        if (c == traits_type::eof() || (i > 0 && (c & kRecordMark)))
          fail(column,
               fmt::format("a CBN record of {} byte{}, where a card has 160{}", i,
                           i == 1 ? "" : "s", c == traits_type::eof() ? " (the deck ends)" : ""));
        if (i == 0 && !(c & kRecordMark))
          fail(1, fmt::format("the card's first byte {} has no record mark (bit 7): a CBN card "
                              "is 160 bytes",
                              hex_byte(c)));
        next_byte();
        const auto byte = static_cast<std::uint8_t>(c);
        if (!odd_parity(byte))
          fail(column, fmt::format("parity error in column {}: byte {} of the card ({}, rows {}) "
                                   "has even parity, where CBN has odd",
                                   column, i + 1, hex_byte(byte), i % 2 ? "4 to 9" : "12 to 3"));
        punches[column - 1] |= static_cast<Punches>((byte & 077) << (i % 2 ? 0 : 6));
      }
      break;
    }
    case Format::simh_bcd: {
      if (peek_byte() == traits_type::eof()) return false;
      ++card_number_;
      const int first = peek_byte();
      if (!(first & kRecordMark))
        fail(1, fmt::format("the card's first byte {} has no record mark (bit 7): a BCD card "
                            "begins with one",
                            hex_byte(first)));
      for (int column = 1;; ++column) {
        const int c = peek_byte();
        if (c == traits_type::eof() || (column > 1 && (c & kRecordMark))) break;
        if (column > kColumns)
          fail(column, "a BCD record of more than 80 bytes, where a card has 80 columns");
        next_byte();
        const auto byte = static_cast<std::uint8_t>(c);
        if (odd_parity(byte))
          fail(column, fmt::format("parity error in column {}: BCD byte {} has odd parity, "
                                   "where BCD has even",
                                   column, hex_byte(byte)));
        punches[column - 1] = bcd_punches(byte & 077);
      }
      break;
    }
  }
  if (carries_punches(format_)) {
    for (int column = 1; column <= kColumns; ++column)
      card_ += punched_character(punches[column - 1], column);
  }
  if (format_ != Format::image) remember(punches);
  card_ += '\n';
  return true;
}

CardDecoder::int_type CardDecoder::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  if (format_ == Format::automatic) detect();
  if (format_ == Format::text) {
    if (head_next_ < head_.size()) {
      head_next_ = head_.size();
      setg(head_.data(), head_.data(), head_.data() + head_.size());
      return traits_type::to_int_type(*gptr());
    }
    // As much as the source has read, so that a deck typed in is read a
    // card at a time as it comes.
    if (source_->sgetc() == traits_type::eof()) return traits_type::eof();
    const std::streamsize available =
        std::max<std::streamsize>(1, std::min<std::streamsize>(source_->in_avail(), pass_.size()));
    const std::streamsize n = source_->sgetn(pass_.data(), available);
    if (n <= 0) return traits_type::eof();
    setg(pass_.data(), pass_.data(), pass_.data() + n);
    return traits_type::to_int_type(*gptr());
  }
  if (!decode_card()) return traits_type::eof();
  setg(card_.data(), card_.data(), card_.data() + card_.size());
  return traits_type::to_int_type(*gptr());
}

std::string encode_card(Format format, Keypunch keypunch, std::string_view card,
                        const std::string& deck, int card_number) {
  const std::string columns = card_columns(card, deck, card_number);
  auto fail = [&](int column, const std::string& message) -> void {
    throw fio::DeckError(deck, card_number, column, message);
  };
  std::string out;
  switch (format) {
    case Format::automatic:
    case Format::text: {
      out = columns.substr(0, columns.find_last_not_of(' ') + 1);
      out += '\n';
      return out;
    }
    case Format::image:
      for (int column = 1; column <= kColumns; ++column)
        if (columns[column - 1] == '\n' || columns[column - 1] == '\r')
          fail(column, fmt::format("a line end in column {} cannot be an image's column", column));
      return columns;
    case Format::ebcdic:
      for (int column = 1; column <= kColumns; ++column) {
        const std::optional<std::uint8_t> byte = cp037_byte(columns[column - 1]);
        if (!byte)
          fail(column, fmt::format("'{}' in column {} has no EBCDIC byte in code page 037",
                                   fio::printable(columns.substr(column - 1, 1)), column));
        out += static_cast<char>(*byte);
      }
      return out;
    default: break;
  }
  const CardPunches punches = punch_card(keypunch, columns, deck, card_number);
  if (format == Format::column_binary) {
    for (Punches p : punches) {
      out += static_cast<char>((p & 0x00f) << 4);
      out += static_cast<char>((p >> 4) & 0xff);
    }
  } else if (format == Format::simh_cbn) {
    for (Punches p : punches)
      for (unsigned half : {static_cast<unsigned>(p >> 6) & 077u, p & 077u})
        out += static_cast<char>(half |
                                 (odd_parity(static_cast<std::uint8_t>(half)) ? 0 : kParityBit));
    out[0] = static_cast<char>(out[0] | kRecordMark);
  } else {  // simh_bcd: a blank is 020; trailing blanks are left off, as SIMH's punch does
    int last = kColumns;
    while (last > 1 && punches[last - 1] == 0) --last;
    for (int column = 1; column <= last; ++column) {
      const std::optional<std::uint8_t> code = bcd_code(punches[column - 1]);
      if (!code)
        fail(column, fmt::format("column {} is punched {}, which BCD has no code for", column,
                                 punch_names(punches[column - 1])));
      out += static_cast<char>(*code | (odd_parity(*code) ? kParityBit : 0));
    }
    out[0] = static_cast<char>(out[0] | kRecordMark);
  }
  return out;
}

CardPunches punch_card(Keypunch keypunch, std::string_view card, const std::string& deck,
                       int card_number) {
  const std::string columns = card_columns(card, deck, card_number);
  CardPunches punches{};
  for (int column = 1; column <= kColumns; ++column) {
    const char c = columns[column - 1];
    const std::optional<Punches> p = punches_of(keypunch, c);
    if (!p) {
      const bool lower = c >= 'a' && c <= 'z';
      throw fio::DeckError(deck, card_number, column,
                           fmt::format("'{}' in column {} has no key on {}{}",
                                       fio::printable(std::string(1, c)), column,
                                       keypunch_name(keypunch),
                                       lower ? ": a keypunch punches capitals" : ""));
    }
    punches[column - 1] = *p;
  }
  return punches;
}

}  // namespace solwave::cards
