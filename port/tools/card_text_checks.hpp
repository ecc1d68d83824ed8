// What `solwave check` says of a card's text before any READ takes it: a
// tab, a control character, a byte that is not ASCII (a card punch has
// none; a UTF-8 character takes two or more columns), anything but blanks
// past column 80 (the FORMATs never read it).
#pragma once

#include <string>
#include <vector>

#include "tools/deck_listing.hpp"

namespace solwave::tools {

// The warnings of card number's text, each kind once, added to out.
void check_card_text(int number, const std::string& text, std::vector<detail::Diagnostic>& out);

}  // namespace solwave::tools
