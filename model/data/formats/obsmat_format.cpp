// ETH's obsmat.txt (BIWI): 8 columns per row, `frame ped pos_x pos_z pos_y v_x v_z v_y`,
// metres and metres per second in the ground plane x-y (z is height, unused).
#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope::formats {

TrajectoryFile ReadObsmat(const std::string& text, const std::string& path, double max_abs) {
  TrajectoryFile file;
  ForEachLine(text, [&](int line, std::string_view s) {
    const std::string where = Where(path, line);
    CheckText(s, where, "obsmat rows of 8 numbers");
    const std::vector<std::string_view> tokens = SplitFields(s);
    const int n = static_cast<int>(tokens.size());
    if (n == 0 || tokens[0][0] == '#') return;
    if (n != 8) {
      throw UserError(where + "expected 8 columns (frame ped pos_x pos_z pos_y v_x v_z v_y), found " + std::to_string(n));
    }
    TrajectoryRow r;
    r.line = line;
    r.frame = ParseId(tokens[0], "1", "frame id", where);
    r.ped = static_cast<int>(ParseId(tokens[1], "2", "pedestrian id", where));
    r.x = ParseNumber(tokens[2], "3 (pos_x)", where);
    ParseNumber(tokens[3], "4 (pos_z)", where);
    r.y = ParseNumber(tokens[4], "5 (pos_y)", where);
    for (int c = 5; c < 8; ++c) ParseNumber(tokens[c], std::to_string(c + 1), where);
    CheckCoordinates(r, max_abs, "3 (pos_x)", "5 (pos_y)", where);
    file.rows.push_back(r);
  });
  if (file.rows.empty()) throw UserError(path + ":1: empty file, expected obsmat rows of 8 numbers");
  return file;
}

std::string WriteObsmat(const TrajectoryFile& f) {
  std::string out;
  for (const TrajectoryRow& r : f.rows) {
    if (!r.known) throw UserError("obsmat: has no way to write an unknown position (frame " + std::to_string(r.frame) +
                                  ", pedestrian " + std::to_string(r.ped) + ")");
    out += std::to_string(r.frame) + " " + std::to_string(r.ped) + " " + Number(r.x) + " 0 " + Number(r.y) + " 0 0 0\n";
  }
  return out;
}

}  // namespace modescope::formats
