#pragma once
// Grouped or stacked bar charts drawn with the canvas primitives: axes, ticks,
// group labels, a legend and a title.
#include <utility>
#include <string>
#include <vector>

#include "renderer/canvas.h"

namespace modescope {

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> groups;          // along x
  std::vector<std::string> series;          // one colour each, in the legend
  std::vector<std::vector<double>> values;  // [group][series], non-negative
  std::vector<Color> colors;                // per series
  bool stacked = false;                     // stack the series of a group instead of side by side
  double y_max = 0;                         // 0: from the data
  // Optional interval per bar, [group][series] = (low, high), drawn as a whisker
  // with caps (side-by-side charts only); empty: none.
  std::vector<std::vector<std::pair<double, double>>> intervals;
};

// Where the chart put things, so tests (and callers) can find them.
struct BarChartLayout {
  float plot_left = 0, plot_right = 0, plot_top = 0, plot_bottom = 0;
  double y_max = 0;
  // Centre x of bar (group g, series s), and the pixel y of value v.
  std::vector<std::vector<float>> bar_center_x;
  float YOf(double v) const { return plot_bottom - static_cast<float>(v / y_max) * (plot_bottom - plot_top); }
};

// Draws the chart over the whole canvas (after Clear) and returns its layout.
BarChartLayout DrawBarChart(Canvas& canvas, const BarChart& chart);

}  // namespace modescope
