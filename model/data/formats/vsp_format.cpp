#include "model/data/formats/vsp_format.h"

#include <fstream>
#include <sstream>

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope {
namespace {

// The numbers before the " - comment" of a .vsp line.
std::vector<std::string_view> NumbersOf(std::string_view line) {
  if (const size_t dash = line.find(" - "); dash != std::string_view::npos) line = line.substr(0, dash);
  return formats::SplitFields(line);
}

}  // namespace

std::vector<VspSpline> ParseVsp(const std::string& text, const std::string& path) {
  std::vector<std::pair<int, std::string_view>> lines;
  formats::ForEachLine(text, [&](int n, std::string_view s) {
    if (!formats::SplitFields(s).empty()) lines.push_back({n, s});
  });
  size_t i = 0;
  auto next = [&](const char* what) {
    CheckUser(i < lines.size(), path + ": ends before " + what);
    return lines[i++];
  };
  auto count = [&](const char* what) {
    const auto [n, s] = next(what);
    const auto f = NumbersOf(s);
    const std::string where = formats::Where(path, n);
    CheckUser(!f.empty(), where + "expected " + what);
    return formats::ParseId(f[0], what, "a count", where);
  };
  const long splines = count("the number of splines");
  CheckUser(splines >= 1 && splines <= 100000, path + ": expected 1 .. 100000 splines, got " + std::to_string(splines));
  std::vector<VspSpline> out;
  for (long k = 0; k < splines; ++k) {
    VspSpline sp;
    sp.ped = static_cast<int>(k + 1);
    const long points = count("a spline's number of control points");
    CheckUser(points >= 1 && points <= 1000000, path + ": spline " + std::to_string(k + 1) + " has " + std::to_string(points) + " control points");
    for (long p = 0; p < points; ++p) {
      const auto [n, s] = next("a control point");
      const std::string where = formats::Where(path, n);
      const auto f = NumbersOf(s);
      CheckUser(f.size() == 4, where + "expected a control point `x y frame gaze`, got " + std::to_string(f.size()) + " numbers");
      VspControlPoint c;
      c.x = formats::ParseNumber(f[0], "x", where);
      c.y = formats::ParseNumber(f[1], "y", where);
      c.frame = static_cast<int>(formats::ParseId(f[2], "frame", "a frame", where));
      formats::ParseNumber(f[3], "gaze", where);
      CheckUser(sp.points.empty() || c.frame > sp.points.back().frame, where + "frame " + std::to_string(c.frame) +
                                                                           " does not follow the spline's previous one");
      sp.points.push_back(c);
    }
    out.push_back(std::move(sp));
  }
  return out;
}

std::vector<VspSpline> ReadVspFile(const std::string& path) {
  return ParseVsp(ReadTextFile(path, "the annotation file"), path);
}

}  // namespace modescope
