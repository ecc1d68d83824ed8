// The one way a message quotes text it did not write (quoting/printable.hpp).
#include "quoting/printable.hpp"

#include <gtest/gtest.h>

#include <string>

namespace solwave::quoting {
namespace {

TEST(Printable, PrintableAsciiIsKept) {
  EXPECT_EQ(printable("fig06.deck"), "fig06.deck");
  EXPECT_EQ(printable(" ~!\"#$%&'()*+,-./09:;<=>?@AZ[]^_`az{|}"),
            " ~!\"#$%&'()*+,-./09:;<=>?@AZ[]^_`az{|}");
  EXPECT_EQ(printable(""), "");
}

TEST(Printable, EveryOtherByteAndTheBackslashAreEscapedOnce) {
  EXPECT_EQ(printable(std::string("bad\nname\x1b[31m.deck")), "bad\\x0aname\\x1b[31m.deck");
  EXPECT_EQ(printable(std::string("\x00\x01\xff", 3)), "\\x00\\x01\\xff");
  EXPECT_EQ(printable("a\\b"), "a\\x5cb");
  EXPECT_EQ(printable("\x7f\t\r"), "\\x7f\\x09\\x0d");
  EXPECT_EQ(printable("donn\xc3\xa9"
                      "es"),
            "donn\\xc3\\xa9es");
}

TEST(Printable, ALongTextIsCutAndItsLengthSaid) {
  const std::string shown(kShownBytes, 'a');
  EXPECT_EQ(printable(shown), shown);
  EXPECT_EQ(printable(shown + "b"), shown + "... (201 bytes)");
  EXPECT_EQ(printable(std::string(100000, 'x')),
            std::string(kShownBytes, 'x') + "... (100000 bytes)");
  // The limit counts the text's bytes, not their escapes.
  const std::string zeros(1000, '\0');
  std::string escaped;
  for (std::size_t i = 0; i < kShownBytes; ++i) escaped += "\\x00";
  EXPECT_EQ(printable(zeros), escaped + "... (1000 bytes)");
}

TEST(Printable, ItsOutputIsOneLineOfPrintableBytes) {
  std::string every;
  for (int byte = 0; byte < 256; ++byte) every += static_cast<char>(byte);
  // Under the limit, which adds its "...".
  for (char c : printable(every.substr(0, kShownBytes)) + printable(every.substr(kShownBytes))) {
    const auto byte = static_cast<unsigned char>(c);
    EXPECT_TRUE(byte >= 0x20 && byte < 0x7f) << int(byte);
  }
}

TEST(WithoutControls, OnlyControlCharactersAreEscaped) {
  EXPECT_EQ(without_controls("a\\x00 b... (3 bytes) \xc3\xa9"), "a\\x00 b... (3 bytes) \xc3\xa9");
  EXPECT_EQ(without_controls(std::string("x\ny\x1b[2J\x7f\0", 9)), "x\\x0ay\\x1b[2J\\x7f\\x00");
}

}  // namespace
}  // namespace solwave::quoting
