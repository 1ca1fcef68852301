#pragma once
// UCY's original pixel annotation (Crowds-by-Example .vsp): splines whose control
// points are `x y frame gaze`, pixels with (0, 0) at the image centre and y up.
// Spline i (from 1) is pedestrian i of our UCY files, which were derived from these
// files; the reader keeps the splines and skips the obstacles that may follow them.
#include <string>
#include <vector>

namespace modescope {

struct VspControlPoint {
  double x = 0, y = 0;  // pixels from the image centre, y up
  int frame = 0;
};

struct VspSpline {
  int ped = 0;  // 1-based order in the file
  std::vector<VspControlPoint> points;  // frames ascending
};

// Throws UserError naming the file and line: a missing count, a control point with
// other than 4 numbers, frames going backwards, fewer splines than announced.
std::vector<VspSpline> ParseVsp(const std::string& text, const std::string& path);
std::vector<VspSpline> ReadVspFile(const std::string& path);

}  // namespace modescope
