// Comparing printouts: empty when equal, else where and how they first differ.
#pragma once

#include <string>

namespace solwave::test {

std::string first_difference(const std::string& expected, const std::string& actual);

}  // namespace solwave::test
