// The card-media decoders under arbitrary bytes (cards/card_media.hpp):
// input = an options byte (the medium, auto included, and the keypunch),
// then the deck. Every card decoded is 80 columns and a line end, written
// back on its medium and read again it is the same card, a bad record is a
// DeckError whose message prints, and check of the medium reports every bad
// record as a diagnostic at its place (none escapes it, after the STOP too).
#include <istream>
#include <sstream>
#include <string>

#include "cards/card_media.hpp"
#include "fortran_io/deck_error.hpp"
#include "fuzz/targets/checks.hpp"
#include "tools/deck_check.hpp"

namespace solwave::fuzz {

namespace {

void require_printable(const std::string& text) {
  for (char c : text)
    require(c >= 0x20 && c < 0x7f, "a message with a byte that does not print: " + text);
}

}  // namespace

int card_media_target(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr cards::Format formats[] = {cards::Format::automatic,     cards::Format::text,
                                              cards::Format::image,         cards::Format::ebcdic,
                                              cards::Format::column_binary, cards::Format::simh_cbn,
                                              cards::Format::simh_bcd};
  const cards::Format format = formats[data[0] % 7];
  const cards::Keypunch keypunch = cards::kKeypunches[(data[0] >> 3) % 3];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  cards::CardDecoder decoder(in, "fuzz", format, keypunch);
  std::istream text(&decoder);
  text.exceptions(std::ios::badbit);
  std::string card;
  try {
    for (int number = 1; std::getline(text, card); ++number) {
      const cards::Format medium = decoder.format();
      if (medium == cards::Format::text) continue;  // passed through as it is
      require(card.size() == 80, "a decoded card of " + std::to_string(card.size()) + " columns");
      const std::string record = cards::encode_card(medium, keypunch, card, "fuzz", number);
      std::istringstream again_in(record);
      cards::CardDecoder again(again_in, "fuzz", medium, keypunch);
      std::istream again_text(&again);
      again_text.exceptions(std::ios::badbit);
      std::string same;
      std::getline(again_text, same);
      require(same == card, "a card that reads otherwise written back: " + fio::printable(card));
    }
  } catch (const fio::DeckError& error) {
    require(error.card() >= 1, "a media error before the first card");
    require(error.column() >= 1 && error.column() <= 81,
            "a media error at column " + std::to_string(error.column()));
    require_printable(error.what());
  }
  // check on the same medium: a bad record anywhere, after the STOP too, is
  // a diagnostic at its card, never an exception out of check_deck.
  std::istringstream again_in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  cards::CardDecoder again(again_in, "fuzz", format, keypunch);
  std::istream deck(&again);
  deck.exceptions(std::ios::badbit);
  std::ostringstream listing, diagnostics;
  tools::CheckOptions options;
  options.listing = false;
  const tools::CheckResult result = tools::check_deck(deck, "fuzz", options, listing, diagnostics);
  require(result.status() >= 0 && result.status() <= 2, "check's status out of 0..2");
  std::istringstream lines(diagnostics.str());
  for (std::string line; std::getline(lines, line);) {
    require(line.rfind("fuzz:", 0) == 0, "a check diagnostic not at its place: " + line);
    require_printable(line);
  }
  return 0;
}

}  // namespace solwave::fuzz
