#include "viewer/scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "analysis/edges_that_matter.h"
#include "analysis/frame_content.h"
#include "analysis/frame_modes.h"
#include "analysis/mode_consensus.h"
#include "analysis/voronoi/voronoi.h"
#include "base/user_error.h"
#include "renderer/figure_file.h"
#include "viewer/commands.h"

namespace modescope {
namespace {

const Color kBackground = Color::Rgb(250, 250, 248);
const Color kGrid = Color::Rgb(226, 226, 222);
const Color kText = Color::Rgb(30, 30, 30);
const Color kAgent = Color::Rgb(220, 30, 30);
const Color kOther = Color::Rgb(150, 150, 150);
const Color kFan = Color::Rgb(40, 90, 200);
const Color kCell = Color::Rgb(90, 110, 150);

const Color kBacking = Color{1, 1, 1, 0.85f};  // under text, so it reads on a photograph

Vec2 V(const Eigen::Vector2d& p) { return p.cast<float>(); }

// "5 cm", "0.25 m": a threshold as a legend says it.
std::string EffectDistance(double m) {
  char buf[32];
  if (m < 1) std::snprintf(buf, sizeof buf, "%g cm", std::round(m * 1000) / 10);
  else std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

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

ViewOptions SizedView(const std::string& size, float dim, const std::string& background, const std::string& homography) {
  ViewOptions sized;
  sized.ParseSize(size);
  sized.dim = dim;
  sized.background = background;
  sized.homography = homography;
  sized.Check();
  return sized;
}

void ViewOptions::Check() const {
  CheckUser(width >= 16 && height >= 16 && width <= 3840 && height <= 2160,
            "--size: expected 16x16 .. 3840x2160, got " + std::to_string(width) + "x" + std::to_string(height));
  CheckUser(k >= 1, "--k: expected at least 1 sample");
  CheckUser(follow_m >= 0, "--follow: expected a span in metres >= 0");
  CheckUser(follow_m == 0 || agent >= 0, "--follow: needs --agent ID (whom to follow)");
  CheckUser(dim >= 0 && dim <= 1, "--dim: expected 0 (the photo as is) .. 1 (white)");
  CheckUser(scale >= 0.25f && scale <= 8, "--scale: expected 0.25 .. 8");
  CheckUser(!homography.empty() <= !background.empty(), "--homography: needs --background IMAGE");
  CheckMinEffect(min_effect_m);
}

SceneViewer::SceneViewer(const Scene& scene, const Predictor& model, const ViewOptions& options)
    : SceneViewer(scene, &model, options) {}

SceneViewer::SceneViewer(const Scene& scene, const Predictor* model, const ViewOptions& options)
    : scene_(scene), model_(model), window_(model ? model->Options().window : WindowOptions{}), o_(options) {
  o_.Check();
  CheckUser(model_ || o_.view == View::kFan, std::string("--view ") + Name(o_.view) +
                                            ": the edges' modes are a model's; give --model (without one, only --view fan "
                                            "of --predictions)");
  if (!o_.neighborhood.empty()) rule_ = std::make_unique<Neighborhood>(Neighborhood::Parse(o_.neighborhood));
  lo_m_ = Eigen::Vector2f(1e9f, 1e9f);
  hi_m_ = Eigen::Vector2f(-1e9f, -1e9f);
  for (const Track& t : scene.tracks) {
    for (const auto& p : t.pos_m) {
      lo_m_ = lo_m_.cwiseMin(V(p));
      hi_m_ = hi_m_.cwiseMax(V(p));
    }
  }
  if (!o_.background.empty()) {
    backdrop_ = std::make_unique<Backdrop>(LoadBackdrop(o_.background, o_.homography, scene, AssetsDir() + "/scenes"));
    if (o_.size_from_image) {
      o_.width = std::clamp(static_cast<int>(std::lround(o_.height * static_cast<double>(backdrop_->image.width) /
                                                          backdrop_->image.height)), 16, 3840);
    }
    base_camera_ = Camera::OnImage(backdrop_->world_to_image, backdrop_->image.width, backdrop_->image.height, o_.width,
                                   o_.height);
  } else {
    base_camera_ = Camera::Fit(lo_m_, hi_m_, o_.width, o_.height, /*margin_px=*/std::min(o_.width, o_.height) * 0.08f);
  }
  camera_ = base_camera_;
  canvas_ = std::make_unique<RasterCanvas>(o_.width, o_.height, o_.scale);
}

SceneViewer::~SceneViewer() = default;

std::vector<int> SceneViewer::BusyFrames() const {
  std::vector<int> frames;
  for (int s = 0; s < scene_.num_steps; ++s) {
    if (!scene_.present[s].empty()) frames.push_back(scene_.FrameOfStep(s));
  }
  return frames;
}

std::vector<Vec2> SceneViewer::Path(const std::vector<Eigen::Vector2f>& world_m) const {
  std::vector<Vec2> px;
  for (const auto& w : world_m) {
    if (!camera_.InFront(w)) break;
    px.push_back(camera_.ToPixel(w));
  }
  return px;
}

void SceneViewer::DrawCells(Canvas& c, const std::vector<Eigen::Vector2d>& pos_m) {
  // The visible world, so cells of pedestrians near the border end at the image edge;
  // on a photo, the scene's extent and a margin (the image corners may lie past the horizon).
  Eigen::Vector2f a = lo_m_ - Eigen::Vector2f(2, 2), b = hi_m_ + Eigen::Vector2f(2, 2);
  if (camera_.IsTopView()) {
    a = camera_.ToWorld({0, static_cast<float>(o_.height)});
    b = camera_.ToWorld({static_cast<float>(o_.width), 0});
  }
  const float unit = o_.height / 40.0f;
  for (const auto& cell : VoronoiCells(pos_m, a.cast<double>(), b.cast<double>())) {
    if (cell.empty()) continue;
    std::vector<Eigen::Vector2f> world;
    for (const auto& v : cell) world.push_back(V(v));
    std::vector<Vec2> ring = Path(world);
    if (ring.size() != world.size()) continue;  // part of it past the horizon
    c.FillPolygon(ring, kCell.WithAlpha(0.06f));
    ring.push_back(ring.front());
    c.DrawPolyline(ring, unit * 0.06f, kCell.WithAlpha(0.6f));
  }
}

void SceneViewer::DrawBackground(Canvas& c, int frame) {
  c.Clear(kBackground);
  c.BeginLayer("background");
  if (backdrop_) {
    c.DrawImage(backdrop_->image, camera_.image_top_left, camera_.image_size, 1.0f);
    if (o_.dim > 0) c.FillRect(camera_.image_top_left, camera_.image_top_left + camera_.image_size, Color{1, 1, 1, o_.dim});
  } else {
    // A 1 m grid over the visible area.
    const Eigen::Vector2f w0 = camera_.ToWorld({0, static_cast<float>(o_.height)});
    const Eigen::Vector2f w1 = camera_.ToWorld({static_cast<float>(o_.width), 0});
    for (float x = std::floor(w0.x()); x <= w1.x(); x += 1.0f) {
      c.DrawPolyline({camera_.ToPixel({x, w0.y()}), camera_.ToPixel({x, w1.y()})}, 1.0f, kGrid);
    }
    for (float y = std::floor(w0.y()); y <= w1.y(); y += 1.0f) {
      c.DrawPolyline({camera_.ToPixel({w0.x(), y}), camera_.ToPixel({w1.x(), y})}, 1.0f, kGrid);
    }
  }
  DrawScaleBar(c);
  // Title: scene, frame and time.
  const float unit = o_.height / 40.0f;
  const int step = (frame - scene_.first_frame) / scene_.options.frame_step;
  char title[256];
  std::snprintf(title, sizeof title, "%s   frame %d   t = %.1f s   view: %s", scene_.name.c_str(), frame,
                scene_.TimeOfStep_s(step), Name(o_.view));
  c.BeginLayer("title");
  c.FillRect({0, 0}, {static_cast<float>(o_.width), unit * 2.0f}, kBacking);
  c.DrawText(title, {unit * 0.8f, unit * 1.4f}, unit * 1.0f, kText);
}

void SceneViewer::DrawScaleBar(Canvas& c) {
  const float unit = o_.height / 40.0f;
  c.BeginLayer("scale");
  // The bar is true where it stands: in a top view anywhere, bottom-left; on a photo
  // it lies on the ground at the scene position nearest the view's bottom-left corner
  // from which it fits in the view, along the world axis that runs most to the right.
  Vec2 b0(unit * 1.5f, o_.height - unit * 1.5f), b1;
  float bar_m = 1;
  auto choose_length = [&](float px_per_m) {
    bar_m = 1;
    for (float m : {2.0f, 5.0f, 10.0f}) {
      if (m * px_per_m < o_.width / 5.0f) bar_m = m;
    }
  };
  if (camera_.IsTopView()) {
    const float px_per_m = camera_.PxPerM(camera_.ToWorld(b0));
    choose_length(px_per_m);
    b1 = b0 + Vec2(bar_m * px_per_m, 0);
  } else {
    const float margin = unit * 1.5f;
    auto inside = [&](const Vec2& q) {
      return q.x() >= margin && q.x() <= o_.width - margin && q.y() >= unit * 3.5f && q.y() <= o_.height - margin;
    };
    float best = 1e30f, best_bar_m = 1;
    for (const Track& t : scene_.tracks) {
      for (size_t i = 0; i < t.pos_m.size(); i += 5) {
        const Eigen::Vector2f at = V(t.pos_m[i]);
        const Vec2 q = camera_.ToPixel(at);
        const float d = (q - Vec2(0, static_cast<float>(o_.height))).norm();
        if (d >= best || !inside(q)) continue;
        choose_length(camera_.PxPerM(at));
        Vec2 end_px(0, 0);
        float rightward = -1e30f;
        for (const Eigen::Vector2f& axis : {Eigen::Vector2f(1, 0), Eigen::Vector2f(-1, 0), Eigen::Vector2f(0, 1), Eigen::Vector2f(0, -1)}) {
          if (!camera_.InFront(at + bar_m * axis)) continue;
          const Vec2 e = camera_.ToPixel(at + bar_m * axis);
          const float r = (e - q).normalized().x();
          if (r > rightward) rightward = r, end_px = e;
        }
        if (rightward <= -1e29f || !inside(end_px)) continue;
        best = d;
        best_bar_m = bar_m;
        b0 = q;
        b1 = end_px;
      }
    }
    if (best == 1e30f) return;  // no place in view for it
    bar_m = best_bar_m;
  }
  const Vec2 d = (b1 - b0).normalized(), n(-d.y() * unit * 0.4f, d.x() * unit * 0.4f);
  char label[48];
  std::snprintf(label, sizeof label, camera_.IsTopView() ? "%g m" : "%g m here", bar_m);
  const float size = unit * 0.9f, w = c.TextWidth(label, size);
  const Vec2 text_at = b0.cwiseMin(b1) + Vec2(0, -unit * 0.7f);
  if (backdrop_) c.FillRect(text_at + Vec2(-unit * 0.2f, -size), text_at + Vec2(w + unit * 0.2f, unit * 0.3f), kBacking);
  c.DrawPolyline({b0, b1}, unit * 0.25f, kText);
  c.DrawPolyline({b0 - n, b0 + n}, unit * 0.15f, kText);
  c.DrawPolyline({b1 - n, b1 + n}, unit * 0.15f, kText);
  c.DrawText(label, text_at, size, kText);
}

void SceneViewer::DrawLegend(Canvas& c, bool modes, bool fan, const EdgeCounts& counts) {
  const float unit = o_.height / 40.0f, size = unit * 0.9f;
  // With every agent shown, all pedestrians are drawn alike (dark), none red.
  enum class Mark { kDisc, kLine, kThinLine, kDashed };
  struct Item {
    std::string name;
    Color color;
    Mark mark;
  };
  std::vector<Item> items;
  if (o_.agent >= 0) items = {{"agent", kAgent, Mark::kDisc}, {"other pedestrians", kOther, Mark::kDisc}};
  else items = {{"pedestrians", kText, Mark::kDisc}};
  if (o_.cells) items.push_back({"Voronoi cells", kCell, Mark::kDisc});
  if (modes) {
    for (int m = 0; m < model_->Options().modes; ++m) {
      const std::string name = m < static_cast<int>(o_.mode_names.size()) ? o_.mode_names[m] : "mode " + std::to_string(m + 1);
      items.push_back({name, ModeColor(m), Mark::kDisc});
    }
    if (counts.measured) {
      char note[128];
      std::snprintf(note, sizeof note, "does nothing, < %s (%d)", EffectDistance(o_.min_effect_m).c_str(), counts.nothing);
      items.push_back({note, kOther, Mark::kThinLine});
      if (counts.unknown > 0) {
        std::snprintf(note, sizeof note, "effect unknown, no full window (%d)", counts.unknown);
        items.push_back({note, kOther, Mark::kDashed});
      }
    }
    if (runs_) {
      char note[96];
      const size_t n = runs_->others.size() + 1;
      if (runs_->min_agreement >= 1 - 1e-9) std::snprintf(note, sizeof note, "the %zu runs disagree", n);
      else std::snprintf(note, sizeof note, "fewer than %.0f %% of %zu runs agree", 100 * runs_->min_agreement, n);
      items.push_back({note, kOther, Mark::kThinLine});
    }
  }
  if (fan) {
    if (predictions_) {
      const std::string name = std::filesystem::path(predictions_->path).filename().string();
      items.push_back({std::to_string(predictions_->k) + " futures of " + name, kFan.WithAlpha(0.6f), Mark::kThinLine});
      items.push_back({o_.single == SingleForecast::kSampleMean ? "their mean (K = 1)" : "its sample 0 (K = 1)", kFan,
                       Mark::kLine});
    } else {
      items.push_back({std::to_string(o_.k) + " sampled futures", kFan.WithAlpha(0.6f), Mark::kThinLine});
      // Named by what it is (--single), not "most likely": the default is the mixture's mean.
      items.push_back({std::string("single forecast, ") + Name(o_.single) + " (K = 1)", kFan, Mark::kLine});
    }
    items.push_back({"ground truth", kText, Mark::kDashed});
  }
  float w = 0;
  for (const auto& it : items) w = std::max(w, c.TextWidth(it.name, size));
  const float box_w = w + unit * 3.2f, box_h = unit * (0.6f + 1.3f * items.size());
  const Vec2 tl(o_.width - box_w - unit, unit * 2.8f);
  c.BeginLayer("legend");
  c.FillRect(tl, tl + Vec2(box_w, box_h), Color{1, 1, 1, 0.9f});
  c.StrokeRect(tl, tl + Vec2(box_w, box_h), 1.0f, kOther);
  for (size_t i = 0; i < items.size(); ++i) {
    const Vec2 row = tl + Vec2(unit * 0.9f, unit * (1.2f + 1.3f * i)), mid = row - Vec2(0, unit * 0.3f);
    const Item& it = items[i];
    const std::vector<Vec2> sample = {mid - Vec2(unit * 0.5f, 0), mid + Vec2(unit * 0.9f, 0)};
    switch (it.mark) {
      case Mark::kDisc: c.FillDisc(mid, unit * 0.4f, it.color); break;
      case Mark::kLine: c.DrawPolyline(sample, unit * 0.22f, it.color); break;
      case Mark::kThinLine: c.DrawPolyline(sample, unit * 0.1f, it.color); break;
      case Mark::kDashed: c.DrawDashedPolyline(sample, unit * 0.14f, unit * 0.5f, unit * 0.35f, it.color); break;
    }
    c.DrawText(it.name, row + Vec2(unit * 1.4f, 0), size, kText);
  }
}

FrameContent SceneViewer::Compute(int frame, bool strict) const {
  FrameRequest r;
  r.agent = o_.agent;
  r.trail_steps = o_.trail_steps;
  r.edges = o_.DrawsEdges();
  r.fan = o_.DrawsFan();
  r.k = o_.k;
  r.seed = o_.seed;
  r.single = o_.single;
  r.rule = rule_.get();
  r.strict = strict;
  r.runs = runs_;
  r.predictions = predictions_;
  r.effects = r.edges && o_.min_effect_m > 0;
  return ComputeFrame(scene_, model_, frame, r);  // it refuses a fan with neither a model nor predictions
}

Image SceneViewer::Render(int frame, bool strict) { return Render(Compute(frame, strict)); }

Image SceneViewer::Render(const FrameContent& content) {
  Draw(content, *canvas_);
  return canvas_->Finish();
}

void SceneViewer::Write(int frame, const std::string& path) {
  const FrameContent content = Compute(frame, /*strict=*/true);
  WriteFigure(path, o_.width, o_.height, o_.scale, [&](Canvas& c) { Draw(content, c); });
}

void SceneViewer::Draw(const FrameContent& content, Canvas& c) {
  const FrameModes& fm = content.modes;
  const int agent = content.agent;
  // Following: centred on the agent where present, else where it was last seen.
  if (o_.follow_m > 0 && agent >= 0) camera_ = base_camera_.ZoomedOn(V(fm.pos_m[agent]), static_cast<float>(o_.follow_m));
  const bool modes = o_.DrawsEdges();
  const bool fan = o_.DrawsFan();
  const float unit = o_.height / 40.0f, dot = std::max(3.0f, unit * 0.35f);
  DrawBackground(c, content.frame);
  if (o_.cells) {
    c.BeginLayer("cells");
    DrawCells(c, fm.pos_m);
  }

  // Past tracks of everyone present.
  c.BeginLayer("trails");
  for (size_t i = 0; i < content.trails.size(); ++i) {
    const bool is_agent = static_cast<int>(i) == agent;
    c.DrawPolyline(Path(content.trails[i]), is_agent ? unit * 0.2f : unit * 0.1f, is_agent ? kAgent : kOther.WithAlpha(0.7f));
  }

  std::vector<int> neighbour_mode(fm.ped_ids.size(), -1);
  EdgeCounts counts;
  counts.measured = o_.min_effect_m > 0 && !content.effect_m.empty();
  if (modes) {
    c.BeginLayer("edges");
    for (size_t i = 0; i < fm.edges.size(); ++i) {
      const EdgeMode& e = fm.edges[i];
      if (agent >= 0 && e.agent != agent) continue;
      const Vec2 a = camera_.ToPixel(V(fm.pos_m[e.agent])), b = camera_.ToPixel(V(fm.pos_m[e.neighbor]));
      // An edge the runs do not agree on: thin and grey, its mode not claimed.
      if (runs_ && i < content.agreement.size() && content.agreement[i] < runs_->min_agreement - 1e-9) {
        c.DrawPolyline({a, agent >= 0 ? b : 0.5f * (a + b)}, unit * 0.06f, kOther.WithAlpha(0.8f));
        continue;
      }
      const Vec2 end = agent >= 0 ? b : 0.5f * (a + b);
      if (o_.min_effect_m > 0 && i < content.effect_m.size()) {
        const double effect = content.effect_m[i];
        // No window of the model's length to measure it: dashed, its mode's colour kept.
        if (std::isnan(effect)) {
          ++counts.unknown;
          c.DrawDashedPolyline({a, end}, unit * 0.08f, unit * 0.35f, unit * 0.25f, ModeColor(e.mode).WithAlpha(0.7f));
          if (agent >= 0) neighbour_mode[e.neighbor] = e.mode;
          continue;
        }
        // An edge that moves the forecast by less than the threshold: thin and grey, its mode not claimed.
        if (effect < o_.min_effect_m) {
          ++counts.nothing;
          c.DrawPolyline({a, end}, unit * 0.06f, kOther.WithAlpha(0.8f));
          continue;
        }
      }
      // Opacity from the mode's probability (the first run's; full with several runs); with every
      // agent drawn, each half-edge shows i's mode toward j.
      const float alpha = runs_ ? 1.0f : 0.25f + 0.75f * e.probs[e.mode];
      const Color col = ModeColor(e.mode).WithAlpha(alpha);
      if (agent >= 0) {
        c.DrawPolyline({a, b}, unit * 0.18f, col);
        neighbour_mode[e.neighbor] = e.mode;
      } else {
        c.DrawPolyline({a, 0.5f * (a + b)}, unit * 0.14f, col);
      }
    }
  }

  if (content.fan) {
    c.BeginLayer("fan");
    const Window& win = content.fan->window;
    const Futures& f = content.fan->futures;
    const int obs = window_.obs_steps;
    for (int a = 0; a < f.agents; ++a) {
      if (o_.agent >= 0 && win.ped_ids[a] != o_.agent) continue;
      const Eigen::Vector2f start(win.Pos(a, obs - 1, 0), win.Pos(a, obs - 1, 1));
      for (int s = 0; s < f.k; ++s) {
        std::vector<Eigen::Vector2f> path = {start};
        for (int t = 0; t < f.pred_steps; ++t) path.push_back({f.At(s, a, t, 0), f.At(s, a, t, 1)});
        c.DrawPolyline(Path(path), unit * 0.07f, kFan.WithAlpha(0.25f));
      }
      std::vector<Eigen::Vector2f> ml = {start}, truth = {start};
      for (int t = 0; t < f.pred_steps; ++t) {
        ml.push_back({f.MostLikely(a, t, 0), f.MostLikely(a, t, 1)});
        truth.push_back({win.Pos(a, obs + t, 0), win.Pos(a, obs + t, 1)});
      }
      c.DrawPolyline(Path(ml), unit * 0.22f, kFan);
      c.DrawDashedPolyline(Path(truth), unit * 0.14f, unit * 0.5f, unit * 0.35f, kText);
    }
  }

  // Pedestrians on top: agent red, neighbours in their mode colour, others grey.
  c.BeginLayer("agents");
  for (size_t i = 0; i < fm.ped_ids.size(); ++i) {
    const Vec2 p = camera_.ToPixel(V(fm.pos_m[i]));
    // On a photo a white rim keeps grey and dark discs apart from the pavement.
    if (backdrop_) c.FillDisc(p, (static_cast<int>(i) == agent ? dot * 1.5f : dot) + std::max(1.0f, unit * 0.1f), Color{1, 1, 1, 0.9f});
    if (static_cast<int>(i) == agent) {
      c.FillDisc(p, dot * 1.5f, kAgent);
      continue;
    }
    const Color col = neighbour_mode[i] >= 0 ? ModeColor(neighbour_mode[i]) : (agent >= 0 ? kOther : kText);
    c.FillDisc(p, dot, col);
    // Heading: an arrow along the last offset (0.4 s), scaled to be visible.
    const Eigen::Vector2d v = fm.offset_m[i];
    if (v.norm() > 0.02 && camera_.InFront(V(fm.pos_m[i] + v * 2.5))) c.DrawArrow(p, camera_.ToPixel(V(fm.pos_m[i] + v * 2.5)), dot * 0.4f, dot * 1.2f, col.WithAlpha(0.8f));
  }
  if (o_.highlight >= 0) {
    const int h = fm.IndexOf(o_.highlight);
    if (h >= 0) c.StrokeDisc(camera_.ToPixel(V(fm.pos_m[h])), dot * 2.4f, std::max(1.5f, unit * 0.12f), kText);
  }
  DrawLegend(c, modes, fan, counts);
  c.BeginLayer("");
}

}  // namespace modescope
