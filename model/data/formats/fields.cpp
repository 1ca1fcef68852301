#include "model/data/formats/fields.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/user_error.h"

namespace modescope::formats {

std::string Where(const std::string& path, int line) { return path + ":" + std::to_string(line) + ": "; }

std::string Shorten(std::string_view token) {
  std::string s;
  for (char c : token.substr(0, 24)) s += (static_cast<unsigned char>(c) >= 32 && c != 127) ? c : '?';
  if (token.size() > 24) s += "...";
  return s;
}

double ParseNumber(std::string_view token, const std::string& column, const std::string& where) {
  double value = 0.0;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (!token.empty() && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    throw UserError(where + "column " + column + ": value out of range, found \"" + Shorten(token) + "\"");
  }
  if (ec != std::errc() || ptr != end) {
    throw UserError(where + "column " + column + ": expected a number, found \"" + Shorten(token) + "\"");
  }
  if (!std::isfinite(value)) {
    throw UserError(where + "column " + column + ": expected a finite number, found \"" + Shorten(token) + "\"");
  }
  return value;
}

long ParseId(std::string_view token, const std::string& column, const char* what, const std::string& where) {
  const double v = ParseNumber(token, column, where);
  if (v != std::floor(v)) {
    throw UserError(where + "column " + column + ": expected an integer " + what + ", found \"" + Shorten(token) + "\"");
  }
  if (v < 0 || v > 2.0e9) {
    throw UserError(where + "column " + column + ": " + what + " out of range [0, 2e9], found \"" + Shorten(token) + "\"");
  }
  return static_cast<long>(v);
}

void CheckCoordinates(const TrajectoryRow& r, double max_abs, const std::string& x_column, const std::string& y_column,
                      const std::string& where) {
  if (!r.known) return;
  for (int c = 0; c < 2; ++c) {
    const double v = c == 0 ? r.x : r.y;
    if (std::abs(v) > max_abs) {
      std::ostringstream m;
      m << where << "column " << (c == 0 ? x_column : y_column) << ": coordinate out of range (|v| <= " << max_abs
        << " m), found " << v;
      throw UserError(m.str());
    }
  }
}

void CheckText(std::string_view s, const std::string& where, const char* expected) {
  const size_t first = s.find_first_not_of(" \t");
  const bool comment = first != std::string_view::npos && s[first] == '#';
  for (unsigned char c : s) {
    if (c == 0 || (c < 0x20 && c != '\t') || c == 0x7f || (c >= 0x80 && !comment)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw UserError(where + "binary data (byte " + hex + "), expected " + expected);
    }
  }
}

std::vector<std::string_view> SplitFields(std::string_view s) {
  std::vector<std::string_view> fields;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    fields.push_back(s.substr(i, j - i));
    i = j;
  }
  return fields;
}

std::string Number(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::to_string(v);
}

}  // namespace modescope::formats
