#include "renderer/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include "base/user_error.h"

namespace modescope {
namespace {

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `n` ticks up to `max`.
double NiceStep(double max, int n) {
  const double raw = max / n, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace

BarChartLayout DrawBarChart(Canvas& c, const BarChart& ch) {
  if (ch.values.size() != ch.groups.size() || ch.colors.size() < ch.series.size()) {
    throw UserError("chart: values must have one row per group and colours one per series");
  }
  const float w = static_cast<float>(c.width()), h = static_cast<float>(c.height());
  const float unit = h / 30.0f, text = unit * 0.8f;
  const Color ink{0.12f, 0.12f, 0.12f, 1}, grid{0.85f, 0.85f, 0.85f, 1};
  BarChartLayout L;
  L.plot_left = unit * 4.5f;
  float legend_w = 0;
  for (const std::string& name : ch.series) legend_w = std::max(legend_w, c.TextWidth(name, text));
  L.plot_right = std::max(L.plot_left + unit * 4, w - legend_w - unit * 3.0f);
  L.plot_top = unit * 3.0f;
  L.plot_bottom = h - unit * 3.0f;
  double max = ch.y_max;
  if (max <= 0) {
    for (const auto& row : ch.values) {
      double stack = 0;
      for (double v : row) {
        max = std::max(max, v);
        stack += v;
      }
      if (ch.stacked) max = std::max(max, stack);
    }
    for (const auto& row : ch.intervals)
      for (const auto& iv : row) max = std::max(max, iv.second);
  }
  if (max <= 0) max = 1;
  const double step = NiceStep(max, 5);
  L.y_max = std::ceil(max / step - 1e-9) * step;

  c.DrawText(ch.title, {L.plot_left, unit * 1.6f}, unit * 1.0f, ink);
  // Horizontal grid lines and y ticks.
  for (double v = 0; v <= L.y_max + 1e-9; v += step) {
    const float y = L.YOf(v);
    c.DrawPolyline({{L.plot_left, y}, {L.plot_right, y}}, 1.0f, grid);
    char label[32];
    std::snprintf(label, sizeof label, "%g", v);
    c.DrawText(label, {L.plot_left - c.TextWidth(label, text) - unit * 0.4f, y + text * 0.35f}, text, ink);
  }
  c.DrawText(ch.y_label, {unit * 0.3f, L.plot_top - unit * 0.6f}, text, ink);
  // Bars.
  const size_t g = ch.groups.size(), s = ch.series.size();
  const float slot = (L.plot_right - L.plot_left) / std::max<size_t>(1, g);
  const float bar = ch.stacked ? slot * 0.6f : slot * 0.8f / std::max<size_t>(1, s);
  L.bar_center_x.assign(g, std::vector<float>(s, 0));
  for (size_t i = 0; i < g; ++i) {
    const float x0 = L.plot_left + slot * i + slot * (ch.stacked ? 0.2f : 0.1f);
    double base = 0;
    for (size_t k = 0; k < s; ++k) {
      const double v = k < ch.values[i].size() ? ch.values[i][k] : 0.0;
      const float left = ch.stacked ? x0 : x0 + bar * k;
      const float top = L.YOf(ch.stacked ? base + v : v), bottom = L.YOf(ch.stacked ? base : 0.0);
      L.bar_center_x[i][k] = left + bar * 0.5f;
      if (v > 0) c.FillRect({left, top}, {left + bar * 0.92f, bottom}, ch.colors[k]);
      base += v;
      if (!ch.stacked && i < ch.intervals.size() && k < ch.intervals[i].size()) {
        // The whisker in dark ink over the bar's middle, caps a third of the bar wide.
        const float x = left + bar * 0.46f, cap = bar * 0.17f;
        const float lo = L.YOf(ch.intervals[i][k].first), hi = L.YOf(ch.intervals[i][k].second);
        const float width = std::max(1.0f, unit * 0.08f);
        c.DrawPolyline({{x, lo}, {x, hi}}, width, ink);
        c.DrawPolyline({{x - cap, lo}, {x + cap, lo}}, width, ink);
        c.DrawPolyline({{x - cap, hi}, {x + cap, hi}}, width, ink);
      }
    }
    const float label_w = c.TextWidth(ch.groups[i], text);
    c.DrawText(ch.groups[i], {L.plot_left + slot * (i + 0.5f) - label_w / 2, L.plot_bottom + unit * 1.3f}, text, ink);
  }
  // Axes on top of the bars.
  c.DrawPolyline({{L.plot_left, L.plot_top}, {L.plot_left, L.plot_bottom}, {L.plot_right, L.plot_bottom}}, 1.5f, ink);
  // Legend to the right of the plot.
  for (size_t k = 0; k < s; ++k) {
    const Vec2 p(L.plot_right + unit * 1.0f, L.plot_top + unit * (0.8f + 1.3f * k));
    c.FillRect(p - Vec2(0, unit * 0.7f), p + Vec2(unit * 0.7f, 0), ch.colors[k]);
    c.DrawText(ch.series[k], p + Vec2(unit * 1.1f, 0), text, ink);
  }
  return L;
}

}  // namespace modescope
