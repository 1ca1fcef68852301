#pragma once
// An option that is one of a few names is an enum with one table of its names, in the enum's
// order: Name() reads the table, ParseName() reads it back and refuses anything else in one line
// naming the option ("--variant: expected v1, v3, v4, v5 or lstm, got \"v9\"").
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "base/user_error.h"

namespace modescope {

// "a, b or c".
std::string ListOfNames(const char* const* names, size_t count);

template <typename Enum, size_t N>
Enum ParseName(const std::array<const char*, N>& names, std::string_view text, const std::string& option) {
  for (size_t k = 0; k < N; ++k)
    if (text == names[k]) return static_cast<Enum>(k);
  throw UserError(option + ": expected " + ListOfNames(names.data(), N) + ", got \"" + std::string(text) + "\"");
}

}  // namespace modescope
