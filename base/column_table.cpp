#include "base/column_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace modescope {
namespace {

// A damaged cell can be very long or binary: quote at most 40 printable characters of it.
std::string Shown(std::string_view v) {
  std::string shown;
  for (char c : v.substr(0, 40)) shown += (c >= 32 && c < 127) ? c : '?';
  return "\"" + shown + (v.size() > 40 ? "...\"" : "\"");
}

}  // namespace

void AppendCsvCell(std::string& out, CellKind kind, int decimals, const Cell& cell) {
  char buf[64];
  switch (kind) {
    case CellKind::kInt: out += std::to_string(cell.integer); break;
    case CellKind::kReal:
    case CellKind::kFloat:
      if (std::isnan(cell.real)) break;  // blank
      std::snprintf(buf, sizeof buf, "%.*f", decimals, cell.real);
      out += buf;
      break;
    case CellKind::kText: out += cell.text; break;
  }
}

void AppendJsonCell(std::string& out, CellKind kind, const Cell& cell) {
  char buf[64];
  switch (kind) {
    case CellKind::kInt: out += std::to_string(cell.integer); break;
    case CellKind::kReal:
    case CellKind::kFloat:
      if (std::isnan(cell.real)) {
        out += "null";
        break;
      }
      std::snprintf(buf, sizeof buf, "%.6g", cell.real);  // what an ostream writes by default
      out += buf;
      break;
    case CellKind::kText:
      out += '"';
      for (char c : cell.text) {
        if (c == '"' || c == '\\') {
          out += '\\';
          out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
      }
      out += '"';
      break;
  }
}

std::vector<std::string_view> SplitCsvCells(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

long long ParseIntCell(std::string_view text, const std::string& column, const std::string& where) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  CheckUser(ec == std::errc() && end == text.data() + text.size() && !text.empty(),
            where + ": expected an integer in the " + column + " column, found " + Shown(text));
  return v;
}

double ParseRealCell(std::string_view text, const std::string& column, const std::string& where) {
  const std::string s(text);
  char* end = nullptr;
  const double v = s.empty() ? 0 : std::strtod(s.c_str(), &end);
  CheckUser(!s.empty() && end == s.c_str() + s.size() && std::isfinite(v),
            where + ": expected a number in the " + column + " column, found " + Shown(text));
  return v;
}

int ParseNameCell(std::string_view text, const char* const* names, size_t count, const std::string& column,
                  const std::string& where) {
  for (size_t k = 0; k < count; ++k)
    if (text == names[k]) return static_cast<int>(k);
  throw UserError(where + ": unknown " + column + " " + Shown(text));
}

void ThrowColumnCount(const std::string& where, size_t expected, size_t found) {
  throw UserError(where + ": expected " + std::to_string(expected) + " columns, found " + std::to_string(found));
}

}  // namespace modescope
