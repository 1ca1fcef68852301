// Our four columns, as ETH/UCY and TrajNet ship them: `frame ped x y`, tabs or
// spaces, `#` comments; `?` for a position to be predicted (TrajNet's test files).
#include <cmath>

#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope::formats {

TrajectoryFile ReadText(const std::string& text, const std::string& path, double max_abs) {
  TrajectoryFile file;
  file.rows.reserve(text.size() / 30);
  ForEachLine(text, [&](int line, std::string_view s) {
    const std::string where = Where(path, line);
    CheckText(s, where, "text rows `frame ped x y`");
    const std::vector<std::string_view> tokens = SplitFields(s);
    const int n = static_cast<int>(tokens.size());
    if (n == 0 || tokens[0][0] == '#') return;  // blank line or comment
    if (n != 4) throw UserError(where + "expected 4 columns (frame ped x y), found " + std::to_string(n));
    TrajectoryRow r;
    r.line = line;
    r.frame = ParseId(tokens[0], "1", "frame id", where);
    r.ped = static_cast<int>(ParseId(tokens[1], "2", "pedestrian id", where));
    const bool unknown_x = tokens[2] == "?", unknown_y = tokens[3] == "?";
    if (unknown_x != unknown_y) throw UserError(where + "expected both coordinates or both \"?\"");
    r.known = !unknown_x;
    if (r.known) {
      r.x = ParseNumber(tokens[2], "3", where);
      r.y = ParseNumber(tokens[3], "4", where);
    }
    CheckCoordinates(r, max_abs, "3", "4", where);
    file.rows.push_back(r);
  });
  if (file.rows.empty()) throw UserError(path + ":1: empty file, expected rows `frame ped x y`");
  return file;
}

std::string WriteText(const TrajectoryFile& f) {
  std::string out;
  for (const TrajectoryRow& r : f.rows) {
    out += std::to_string(r.frame) + "\t" + std::to_string(r.ped) + "\t";
    out += r.known ? Number(r.x) + "\t" + Number(r.y) : std::string("?\t?");
    out += "\n";
  }
  return out;
}

}  // namespace modescope::formats
