#pragma once
// Internal to model/data/: the field parsers, line splitting and number
// printing every format shares, and each format's reader and writer.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "base/column_table.h"

#include "model/data/formats/trajectory_file.h"

namespace modescope::formats {

std::string Where(const std::string& path, int line);  // "path:line: "
std::string Shorten(std::string_view token);           // at most 24 characters, then "..."

// A finite double; `column` names it in the message.
double ParseNumber(std::string_view token, const std::string& column, const std::string& where);
// A frame or pedestrian id: a non-negative integer up to 2e9, possibly written "780.0".
long ParseId(std::string_view token, const std::string& column, const char* what, const std::string& where);
// Refuses |x| or |y| beyond the bound, naming the columns.
void CheckCoordinates(const TrajectoryRow& r, double max_abs, const std::string& x_column, const std::string& y_column,
                      const std::string& where);
// Refuses control bytes (and, outside a '#' comment, non-ASCII): not a text file.
void CheckText(std::string_view line, const std::string& where, const char* expected);

// One line of TrajNet++'s ndjson as JSON (ndjson_format.cpp; the trajectory and the predictions
// readers); throws UserError naming `where` when it is not JSON.
nlohmann::json ParseNdjsonLine(std::string_view line, const std::string& where);

// Calls `f(line_number, line)` for every line, without its "\n" or "\r\n".
template <typename F>
void ForEachLine(const std::string& text, F f) {
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    ++line;
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view s(text.data() + pos, eol - pos);
    pos = eol + 1;
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    f(line, s);
  }
}

// The fields of a line separated by spaces or tabs.
std::vector<std::string_view> SplitFields(std::string_view s);
// The fields of a line separated by commas: base/column_table.h, SplitCsvCells.

// The shortest text that reads back as the same double.
std::string Number(double v);

TrajectoryFile ReadText(const std::string& text, const std::string& path, double max_abs);
std::string WriteText(const TrajectoryFile& f);
TrajectoryFile ReadObsmat(const std::string& text, const std::string& path, double max_abs);
std::string WriteObsmat(const TrajectoryFile& f);
TrajectoryFile ReadCsv(const std::string& text, const std::string& path, double max_abs);
std::string WriteCsv(const TrajectoryFile& f);
TrajectoryFile ReadNdjson(const std::string& text, const std::string& path, double max_abs);
std::string WriteNdjson(const TrajectoryFile& f);

}  // namespace modescope::formats
