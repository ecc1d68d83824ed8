// DeckError: where in the deck a READ failed, in the form compilers use
// for source positions, so that editors and scripts can jump to the card.
#include "deck_error.hpp"

#include <fmt/format.h>

#include <utility>

namespace solwave::fio {

DeckError::DeckError(std::string deck, int card, int column, std::string message)
    : std::runtime_error(fmt::format("{}:{}:{}: error: {}", deck, card, column, message)),
      deck_(std::move(deck)),
      card_(card),
      column_(column),
      message_(std::move(message)) {}

}  // namespace solwave::fio
