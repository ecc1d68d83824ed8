// DeckError: "DECK:CARD:COLUMN: error: MESSAGE", and its parts.
#include "fortran_io/deck_error.hpp"

#include <gtest/gtest.h>

namespace solwave::fio {
namespace {

TEST(DeckError, WhatIsDeckCardColumnAndMessage) {
  DeckError error("fig01.deck", 3, 26, "bad integer \"4O0\" in columns 21-25");
  EXPECT_STREQ(error.what(), "fig01.deck:3:26: error: bad integer \"4O0\" in columns 21-25");
  EXPECT_EQ(error.deck(), "fig01.deck");
  EXPECT_EQ(error.card(), 3);
  EXPECT_EQ(error.column(), 26);
  EXPECT_EQ(error.message(), "bad integer \"4O0\" in columns 21-25");
}

TEST(DeckError, IsARuntimeError) {
  try {
    throw DeckError("-", 1, 1, "end of deck");
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "-:1:1: error: end of deck");
  }
}

}  // namespace
}  // namespace solwave::fio
