// CSV with a header row naming its columns: frame (or frame_id, t), pedestrian
// (ped, ped_id, pedestrian, id, agent_id, track_id), x and y; other columns are
// ignored. An empty or `?` position is unknown.
#include <algorithm>
#include <cctype>

#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope::formats {
namespace {

// SplitCsvCells, each field without surrounding spaces and quotes.
std::vector<std::string_view> Split(std::string_view s) {
  std::vector<std::string_view> out = SplitCsvCells(s);
  for (std::string_view& f : out) {
    while (!f.empty() && (f.front() == ' ' || f.front() == '"')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '"')) f.remove_suffix(1);
  }
  return out;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

}  // namespace

TrajectoryFile ReadCsv(const std::string& text, const std::string& path, double max_abs) {
  TrajectoryFile file;
  int frame_col = -1, ped_col = -1, x_col = -1, y_col = -1;
  size_t columns = 0;
  bool header = false;
  ForEachLine(text, [&](int line, std::string_view s) {
    const std::string where = Where(path, line);
    CheckText(s, where, "CSV text");
    if (s.find_first_not_of(" \t") == std::string_view::npos || s[s.find_first_not_of(" \t")] == '#') return;
    const auto f = Split(s);
    if (!header) {
      header = true;
      columns = f.size();
      for (size_t i = 0; i < f.size(); ++i) {
        const std::string name = Lower(f[i]);
        if (name == "frame" || name == "frame_id" || name == "t") frame_col = static_cast<int>(i);
        else if (name == "ped" || name == "ped_id" || name == "pedestrian" || name == "id" || name == "agent_id" ||
                 name == "track_id")
          ped_col = static_cast<int>(i);
        else if (name == "x") x_col = static_cast<int>(i);
        else if (name == "y") y_col = static_cast<int>(i);
      }
      if (frame_col < 0 || ped_col < 0 || x_col < 0 || y_col < 0) {
        throw UserError(where + "expected a header naming the columns frame, ped, x and y, found \"" +
                        Shorten(s) + "\"");
      }
      return;
    }
    if (f.size() != columns) {
      throw UserError(where + "expected " + std::to_string(columns) + " fields as in the header, found " +
                      std::to_string(f.size()));
    }
    TrajectoryRow r;
    r.line = line;
    r.frame = ParseId(f[frame_col], "frame", "frame id", where);
    r.ped = static_cast<int>(ParseId(f[ped_col], "ped", "pedestrian id", where));
    const bool unknown_x = f[x_col].empty() || f[x_col] == "?", unknown_y = f[y_col].empty() || f[y_col] == "?";
    if (unknown_x != unknown_y) throw UserError(where + "expected both x and y, or neither");
    r.known = !unknown_x;
    if (r.known) {
      r.x = ParseNumber(f[x_col], "x", where);
      r.y = ParseNumber(f[y_col], "y", where);
    }
    CheckCoordinates(r, max_abs, "x", "y", where);
    file.rows.push_back(r);
  });
  if (!header) throw UserError(path + ":1: empty file, expected a CSV header naming frame, ped, x and y");
  if (file.rows.empty()) throw UserError(path + ":2: no rows after the header");
  return file;
}

std::string WriteCsv(const TrajectoryFile& f) {
  std::string out = "frame,ped,x,y\n";
  for (const TrajectoryRow& r : f.rows) {
    out += std::to_string(r.frame) + "," + std::to_string(r.ped) + ",";
    out += r.known ? Number(r.x) + "," + Number(r.y) : std::string("?,?");
    out += "\n";
  }
  return out;
}

}  // namespace modescope::formats
