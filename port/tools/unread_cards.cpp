#include "tools/unread_cards.hpp"

#include <fmt/format.h>

#include <optional>

#include "fortran_io/deck_error.hpp"

namespace solwave::tools {

std::vector<UnreadCardWarning> read_unread_cards(fio::CardReader& reader) {
  const int last_read = reader.cards_read();
  std::optional<fio::DeckError> undecodable;
  try {
    while (reader.next_card()) {
    }
  } catch (const fio::DeckError& error) {
    undecodable = error;
  }
  const std::string stop = fmt::format("the program stops (STOP) after card {}", last_read);
  std::vector<UnreadCardWarning> warnings;
  const int unread = reader.cards_read() - last_read;
  if (unread == 1)
    warnings.push_back(
        {last_read + 1, 1, fmt::format("card {} is never read: {}", last_read + 1, stop)});
  else if (unread > 1)
    warnings.push_back(
        {last_read + 1, 1,
         fmt::format("cards {}-{} are never read: {}", last_read + 1, reader.cards_read(), stop)});
  if (undecodable) {
    // The place and the words of the reader (or of the medium's decoder).
    const int card = undecodable->card();
    warnings.push_back({card, undecodable->column() >= 1 ? undecodable->column() : 1,
                        fmt::format("card {} is never read: {}; nor can it be decoded: {}", card,
                                    stop, undecodable->message())});
  }
  return warnings;
}

bool ends_the_deck(const std::string& message) { return message.starts_with("end of deck"); }

}  // namespace solwave::tools
