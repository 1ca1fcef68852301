#include "viewer/scene_view.h"

#include <cmath>
#include <cstdio>

#include "analysis/frame_modes.h"
#include "analysis/voronoi/voronoi.h"
#include "model/user_error.h"

namespace modescope {
namespace {

const Color kBackground = Color::Rgb(250, 250, 248);
const Color kGrid = Color::Rgb(226, 226, 222);
const Color kText = Color::Rgb(30, 30, 30);
const Color kAgent = Color::Rgb(220, 30, 30);
const Color kOther = Color::Rgb(150, 150, 150);
const Color kFan = Color::Rgb(40, 90, 200);
const Color kCell = Color::Rgb(90, 110, 150);

Vec2 V(const Eigen::Vector2d& p) { return p.cast<float>(); }

}  // namespace

Color ModeColor(int mode) {
  static const Color colors[] = {Color::Rgb(30, 170, 60), Color::Rgb(210, 40, 200), Color::Rgb(255, 140, 0),
                                 Color::Rgb(40, 120, 220), Color::Rgb(120, 80, 40)};
  return colors[mode % 5];
}

void ViewOptions::ParseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x') {
    throw UserError("--size: expected WIDTHxHEIGHT, got \"" + text + "\"");
  }
  width = w;
  height = h;
}

void ViewOptions::Check() const {
  CheckUser(view == "modes" || view == "edges" || view == "fan" || view == "both",
            "--view: expected modes, edges, fan or both, got \"" + view + "\"");
  CheckUser(width >= 16 && height >= 16 && width <= 3840 && height <= 2160,
            "--size: expected 16x16 .. 3840x2160, got " + std::to_string(width) + "x" + std::to_string(height));
  CheckUser(k >= 1, "--k: expected at least 1 sample");
  CheckUser(follow_m >= 0, "--follow: expected a span in metres >= 0");
  CheckUser(follow_m == 0 || agent >= 0, "--follow: needs --agent ID (whom to follow)");
}

SceneViewer::SceneViewer(const Scene& scene, const Predictor& model, const ViewOptions& options)
    : scene_(scene), model_(model), o_(options) {
  o_.Check();
  if (!o_.neighborhood.empty()) rule_ = std::make_unique<Neighborhood>(Neighborhood::Parse(o_.neighborhood));
  Eigen::Vector2f lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
  for (const Track& t : scene.tracks) {
    for (const auto& p : t.pos_m) {
      lo = lo.cwiseMin(V(p));
      hi = hi.cwiseMax(V(p));
    }
  }
  camera_ = Camera::Fit(lo, hi, o_.width, o_.height, /*margin_px=*/std::min(o_.width, o_.height) * 0.08f);
  try {
    canvas_ = std::make_unique<Canvas>(o_.width, o_.height);
  } catch (const std::runtime_error& e) {
    throw UserError(e.what());
  }
}

SceneViewer::~SceneViewer() = default;

std::vector<int> SceneViewer::BusyFrames() const {
  std::vector<int> frames;
  for (int s = 0; s < scene_.num_steps; ++s) {
    if (!scene_.present[s].empty()) frames.push_back(scene_.FrameOfStep(s));
  }
  return frames;
}

void SceneViewer::DrawCells(const std::vector<Eigen::Vector2d>& pos_m) {
  // The visible world, so cells of pedestrians near the border end at the image edge.
  const Eigen::Vector2f a = camera_.ToWorld({0, static_cast<float>(o_.height)});
  const Eigen::Vector2f b = camera_.ToWorld({static_cast<float>(o_.width), 0});
  const float unit = o_.height / 40.0f;
  for (const auto& cell : VoronoiCells(pos_m, a.cast<double>(), b.cast<double>())) {
    if (cell.empty()) continue;
    std::vector<Vec2> ring;
    for (const auto& v : cell) ring.push_back(camera_.ToPixel(V(v)));
    canvas_->FillPolygon(ring, kCell.WithAlpha(0.06f));
    ring.push_back(ring.front());
    canvas_->DrawPolyline(ring, unit * 0.06f, kCell.WithAlpha(0.6f));
  }
}

void SceneViewer::DrawBackground(int frame) {
  Canvas& c = *canvas_;
  c.Clear(kBackground);
  // A 1 m grid over the visible area.
  const Eigen::Vector2f w0 = camera_.ToWorld({0, static_cast<float>(o_.height)});
  const Eigen::Vector2f w1 = camera_.ToWorld({static_cast<float>(o_.width), 0});
  for (float x = std::floor(w0.x()); x <= w1.x(); x += 1.0f) {
    c.DrawPolyline({camera_.ToPixel({x, w0.y()}), camera_.ToPixel({x, w1.y()})}, 1.0f, kGrid);
  }
  for (float y = std::floor(w0.y()); y <= w1.y(); y += 1.0f) {
    c.DrawPolyline({camera_.ToPixel({w0.x(), y}), camera_.ToPixel({w1.x(), y})}, 1.0f, kGrid);
  }
  // Scale bar: the largest of 1, 2, 5, 10 m that fits in a fifth of the width.
  const float unit = o_.height / 40.0f;
  float bar_m = 1;
  for (float m : {2.0f, 5.0f, 10.0f}) {
    if (m * camera_.px_per_m < o_.width / 5.0f) bar_m = m;
  }
  const Vec2 b0(unit * 1.5f, o_.height - unit * 1.5f), b1 = b0 + Vec2(bar_m * camera_.px_per_m, 0);
  c.DrawPolyline({b0, b1}, unit * 0.25f, kText);
  c.DrawPolyline({b0 - Vec2(0, unit * 0.4f), b0 + Vec2(0, unit * 0.4f)}, unit * 0.15f, kText);
  c.DrawPolyline({b1 - Vec2(0, unit * 0.4f), b1 + Vec2(0, unit * 0.4f)}, unit * 0.15f, kText);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", bar_m);
  c.DrawText(label, b0 + Vec2(0, -unit * 0.7f), unit * 0.9f, kText);
  // Title: scene, frame and time.
  const int step = (frame - scene_.first_frame) / scene_.options.frame_step;
  char title[256];
  std::snprintf(title, sizeof title, "%s   frame %d   t = %.1f s   view: %s", scene_.name.c_str(), frame,
                scene_.TimeOfStep_s(step), o_.view.c_str());
  c.FillRect({0, 0}, {static_cast<float>(o_.width), unit * 2.0f}, Color{1, 1, 1, 0.85f});
  c.DrawText(title, {unit * 0.8f, unit * 1.4f}, unit * 1.0f, kText);
}

void SceneViewer::DrawLegend(bool modes, bool fan) {
  Canvas& c = *canvas_;
  const float unit = o_.height / 40.0f, size = unit * 0.9f;
  // With every agent shown, all pedestrians are drawn alike (dark), none red.
  std::vector<std::pair<std::string, Color>> items;
  if (o_.agent >= 0) items = {{"agent", kAgent}, {"other pedestrians", kOther}};
  else items = {{"pedestrians", kText}};
  if (o_.cells) items.push_back({"Voronoi cells", kCell});
  if (modes) {
    for (int m = 0; m < model_.Options().modes; ++m) {
      const std::string name = m < static_cast<int>(o_.mode_names.size()) ? o_.mode_names[m] : "mode " + std::to_string(m + 1);
      items.push_back({name, ModeColor(m)});
    }
  }
  if (fan) items.push_back({std::to_string(o_.k) + " sampled futures", kFan});
  float w = 0;
  for (const auto& it : items) w = std::max(w, c.TextWidth(it.first, size));
  const float box_w = w + unit * 2.6f, box_h = unit * (0.6f + 1.3f * items.size());
  const Vec2 tl(o_.width - box_w - unit, unit * 2.8f);
  c.FillRect(tl, tl + Vec2(box_w, box_h), Color{1, 1, 1, 0.9f});
  c.StrokeRect(tl, tl + Vec2(box_w, box_h), 1.0f, kOther);
  for (size_t i = 0; i < items.size(); ++i) {
    const Vec2 row = tl + Vec2(unit * 0.9f, unit * (1.2f + 1.3f * i));
    c.FillDisc(row - Vec2(0, unit * 0.3f), unit * 0.4f, items[i].second);
    c.DrawText(items[i].first, row + Vec2(unit * 0.8f, 0), size, kText);
  }
}

Image SceneViewer::Render(int frame, bool strict) {
  Canvas& c = *canvas_;
  CheckUser((frame - scene_.first_frame) % scene_.options.frame_step == 0 && frame >= scene_.first_frame,
            "--frame: " + std::to_string(frame) + " is not on the frame grid of " + scene_.name);
  const int step = (frame - scene_.first_frame) / scene_.options.frame_step;
  CheckUser(!strict || (step < scene_.num_steps && !scene_.present[step].empty()),
            "--frame: nobody is present in " + scene_.name + " at frame " + std::to_string(frame));
  const FrameModes fm = ModesAtStep(model_, scene_, step, rule_.get());
  const int agent = o_.agent >= 0 ? fm.IndexOf(o_.agent) : -1;
  CheckUser(!strict || o_.agent < 0 || agent >= 0,
            "--agent: pedestrian " + std::to_string(o_.agent) + " is not present in " + scene_.name + " at frame " +
                std::to_string(frame));
  // Following: centred on the agent where present, else where it was last seen.
  if (o_.follow_m > 0 && agent >= 0) {
    camera_ = Camera::Follow(V(fm.pos_m[agent]), static_cast<float>(o_.follow_m), o_.width, o_.height);
  }
  const bool modes = o_.view == "modes" || o_.view == "edges" || o_.view == "both";
  const bool fan = o_.view == "fan" || o_.view == "both";
  const float unit = o_.height / 40.0f, dot = std::max(3.0f, unit * 0.35f);
  DrawBackground(frame);
  if (o_.cells) DrawCells(fm.pos_m);

  // Past tracks of everyone present.
  for (size_t i = 0; i < fm.ped_ids.size(); ++i) {
    const Track& t = scene_.tracks[scene_.present[step][i].track];
    const int k = scene_.present[step][i].index;
    std::vector<Vec2> trail;
    for (int j = std::max(0, k - o_.trail_steps); j <= k; ++j) trail.push_back(camera_.ToPixel(V(t.pos_m[j])));
    const bool is_agent = static_cast<int>(i) == agent;
    c.DrawPolyline(trail, is_agent ? unit * 0.2f : unit * 0.1f, is_agent ? kAgent : kOther.WithAlpha(0.7f));
  }

  std::vector<int> neighbour_mode(fm.ped_ids.size(), -1);
  if (modes) {
    for (const EdgeMode& e : fm.edges) {
      if (agent >= 0 && e.agent != agent) continue;
      const Vec2 a = camera_.ToPixel(V(fm.pos_m[e.agent])), b = camera_.ToPixel(V(fm.pos_m[e.neighbor]));
      // Opacity from the mode's probability; with every agent drawn, each half-edge shows i's mode toward j.
      const Color col = ModeColor(e.mode).WithAlpha(0.25f + 0.75f * e.probs[e.mode]);
      if (agent >= 0) {
        c.DrawPolyline({a, b}, unit * 0.18f, col);
        neighbour_mode[e.neighbor] = e.mode;
      } else {
        c.DrawPolyline({a, 0.5f * (a + b)}, unit * 0.14f, col);
      }
    }
  }

  if (fan) {
    WindowOptions w = model_.Options().window;
    w.min_agents = 1;
    bool have_window = true;
    Window win;
    try {
      win = WindowEndingObservationAt(scene_, frame, w);
    } catch (const UserError&) {
      if (strict) throw;
      have_window = false;
    }
    if (have_window) {
      const Futures f = model_.Sample({&win}, o_.k, o_.seed)[0];
      for (int a = 0; a < f.agents; ++a) {
        if (o_.agent >= 0 && win.ped_ids[a] != o_.agent) continue;
        const Vec2 start = camera_.ToPixel({win.Pos(a, w.obs_steps - 1, 0), win.Pos(a, w.obs_steps - 1, 1)});
        for (int s = 0; s < f.k; ++s) {
          std::vector<Vec2> path = {start};
          for (int t = 0; t < f.pred_steps; ++t) path.push_back(camera_.ToPixel({f.At(s, a, t, 0), f.At(s, a, t, 1)}));
          c.DrawPolyline(path, unit * 0.07f, kFan.WithAlpha(0.25f));
        }
        std::vector<Vec2> ml = {start}, truth = {start};
        for (int t = 0; t < f.pred_steps; ++t) {
          ml.push_back(camera_.ToPixel({f.MostLikely(a, t, 0), f.MostLikely(a, t, 1)}));
          truth.push_back(camera_.ToPixel({win.Pos(a, w.obs_steps + t, 0), win.Pos(a, w.obs_steps + t, 1)}));
        }
        c.DrawPolyline(ml, unit * 0.22f, kFan);
        c.DrawDashedPolyline(truth, unit * 0.14f, unit * 0.5f, unit * 0.35f, kText);
      }
    } else if (strict) {
      throw UserError("--frame: no window ends its observation at frame " + std::to_string(frame));
    }
  }

  // Pedestrians on top: agent red, neighbours in their mode colour, others grey.
  for (size_t i = 0; i < fm.ped_ids.size(); ++i) {
    const Vec2 p = camera_.ToPixel(V(fm.pos_m[i]));
    if (static_cast<int>(i) == agent) {
      c.FillDisc(p, dot * 1.5f, kAgent);
      continue;
    }
    const Color col = neighbour_mode[i] >= 0 ? ModeColor(neighbour_mode[i]) : (agent >= 0 ? kOther : kText);
    c.FillDisc(p, dot, col);
    // Heading: an arrow along the last offset (0.4 s), scaled to be visible.
    const Eigen::Vector2d v = fm.offset_m[i];
    if (v.norm() > 0.02) c.DrawArrow(p, camera_.ToPixel(V(fm.pos_m[i] + v * 2.5)), dot * 0.4f, dot * 1.2f, col.WithAlpha(0.8f));
  }
  if (o_.highlight >= 0) {
    const int h = fm.IndexOf(o_.highlight);
    if (h >= 0) c.StrokeDisc(camera_.ToPixel(V(fm.pos_m[h])), dot * 2.4f, std::max(1.5f, unit * 0.12f), kText);
  }
  DrawLegend(modes, fan);
  return c.Finish();
}

}  // namespace modescope
