#include "viewer/effects_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/scene_view.h"

namespace modescope {

namespace {

// A closed polyline round the axis-aligned ellipse with centre c and semi-axes (rx, ry) in pixels.
std::vector<Vec2> Ellipse(Vec2 c, float rx, float ry) {
  std::vector<Vec2> pts;
  for (int k = 0; k <= 48; ++k) {
    const float a = 2.0f * static_cast<float>(M_PI) * k / 48;
    pts.emplace_back(c.x() + rx * std::cos(a), c.y() + ry * std::sin(a));
  }
  return pts;
}

}  // namespace

void DrawEffectsFigure(Canvas& canvas, const ModeEffects& e, const std::string& title) {
  const float w = static_cast<float>(canvas.width()), h = static_cast<float>(canvas.height());
  const Color ink = Color::Rgb(40, 40, 40), faint = Color::Rgb(200, 200, 200);
  canvas.Clear(Color::Rgb(255, 255, 255));
  canvas.BeginLayer("title");
  canvas.DrawText(title, {20, 32}, 20, ink);
  canvas.DrawText("mean final effect of an edge held in each mode (against the neighbour left out), agent's frame",
                  {20, 56}, 13, ink);
  // The plot: x sideways (+ away from the neighbour), y along the heading (+ up), in centimetres.
  double extent = 0.02;  // metres, at least 2 cm
  for (const EffectSummary& s : e.held)
    for (const EffectStat* st : {&s.side_m, &s.along_m})
      if (st->ci.valid) extent = std::max({extent, std::abs(st->ci.lo), std::abs(st->ci.hi)});
  extent *= 1.25;
  const float plot = std::min(w - 300, h - 110), left = 30, top = 80;
  const Vec2 origin(left + plot / 2, top + plot / 2);
  const float scale = static_cast<float>(plot / 2 / extent);  // pixels per metre
  auto at = [&](double side, double along) { return Vec2(origin.x() + scale * side, origin.y() - scale * along); };
  canvas.BeginLayer("axes");
  canvas.StrokeRect({left, top}, {left + plot, top + plot}, 1, faint);
  canvas.DrawPolyline({{left, origin.y()}, {left + plot, origin.y()}}, 1, faint);
  canvas.DrawPolyline({{origin.x(), top}, {origin.x(), top + plot}}, 1, faint);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.1f cm", extent * 100);
  canvas.DrawText(buf, {left + plot - canvas.TextWidth(buf, 12) - 4, origin.y() - 6}, 12, ink);
  canvas.DrawText("speeding up", {origin.x() + 6, top + 16}, 12, ink);
  canvas.DrawText("slowing", {origin.x() + 6, top + plot - 8}, 12, ink);
  canvas.DrawText("away", {left + plot - 40, origin.y() + 18}, 12, ink);
  // The agent (heading up) and its neighbour on the left, as icons.
  canvas.BeginLayer("agents");
  canvas.FillDisc(origin, 6, ink);
  canvas.DrawArrow(origin, {origin.x(), origin.y() - 28}, 2, 8, ink);
  canvas.StrokeDisc({left + 24, origin.y()}, 8, 2, Color::Rgb(120, 120, 120));
  canvas.DrawText("neighbour", {left + 6, origin.y() - 14}, 12, Color::Rgb(120, 120, 120));
  canvas.BeginLayer("effects");
  for (int g = 0; g < e.modes; ++g) {
    const EffectSummary& s = e.held[g];
    if (s.side_m.n == 0) continue;
    const Color c = ModeColor(g);
    if (s.side_m.ci.valid && s.along_m.ci.valid) {
      const Vec2 centre = at((s.side_m.ci.lo + s.side_m.ci.hi) / 2, (s.along_m.ci.lo + s.along_m.ci.hi) / 2);
      const float rx = std::max(1.0f, static_cast<float>(scale * (s.side_m.ci.hi - s.side_m.ci.lo) / 2));
      const float ry = std::max(1.0f, static_cast<float>(scale * (s.along_m.ci.hi - s.along_m.ci.lo) / 2));
      canvas.DrawPolyline(Ellipse(centre, rx, ry), 1.5f, c.WithAlpha(0.7f));
    }
    canvas.DrawArrow(origin, at(s.side_m.mean, s.along_m.mean), 3, 10, c);
  }
  // The legend: per mode its label and the numbers the arrow shows.
  canvas.BeginLayer("legend");
  float y = top + 10;
  for (int g = 0; g < e.modes; ++g) {
    const EffectSummary& s = e.held[g];
    const float x = left + plot + 24;
    canvas.FillRect({x, y - 10}, {x + 14, y + 2}, ModeColor(g));
    std::snprintf(buf, sizeof buf, "mode %d: %s", g + 1, e.labels[g].c_str());
    canvas.DrawText(buf, {x + 20, y}, 14, ink);
    std::snprintf(buf, sizeof buf, "final %.1f cm, away %.1f cm", 100 * s.final_m.mean, 100 * s.away_m.mean);
    canvas.DrawText(buf, {x + 20, y + 18}, 12, ink);
    std::snprintf(buf, sizeof buf, "does nothing: %.0f %% of edges", 100 * s.nothing.mean);
    canvas.DrawText(buf, {x + 20, y + 34}, 12, ink);
    y += 62;
  }
  std::snprintf(buf, sizeof buf, "%ld edges, %ld tracks; ellipses: 95 %% intervals", e.edges, e.tracks);
  canvas.DrawText(buf, {left + plot + 24, y}, 12, ink);
}

}  // namespace modescope
