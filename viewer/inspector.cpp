#include "viewer/inspector.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/edges_that_matter.h"
#include "analysis/frame_content.h"
#include "analysis/interaction_types.h"
#include "analysis/frame_modes.h"
#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_table.h"
#include "base/atomic_file.h"
#include "base/base64.h"
#include "base/output_folder.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/predictions/predictions.h"
#include "viewer/scene_view.h"

namespace modescope {
namespace {

// Metres kept to the millimetre: what the page maps through the view's homography.
double Mm(double v) { return std::round(v * 1000.0) / 1000.0; }

std::string Hex(const Color& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround(c.r * 255)),
                static_cast<int>(std::lround(c.g * 255)), static_cast<int>(std::lround(c.b * 255)));
  return buf;
}

// The same text as the modes table's CSV (analysis/mode_table.cpp): the page shows these digits.
std::string Fixed4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// The modes table's effect_m digits.
std::string Fixed5(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", v);
  return buf;
}

// Every window that ends its observation at a frame: its agents, and for each agent its K samples,
// the single forecast and the ground truth, each from the last observed point, as centimetres in
// int16 (base64): [agent][K + 2][1 + pred_steps][x, y]. With `predictions`, their samples (K theirs,
// the single forecast their sample 0) instead of the model's; null where they have none.
nlohmann::json FanOf(const Predictor* model, const Scene& scene, int frame, const InspectorOptions& o,
                     const Predictions* predictions = nullptr) {
  // The views' own fan (analysis/frame_content.h): the same window and the same draws.
  FrameRequest r;
  r.edges = false;
  r.fan = true;
  r.k = o.k;
  r.seed = o.seed;
  r.single = o.single;
  r.strict = false;  // no window ends here: no fan
  r.predictions = predictions;
  const FrameContent c = ComputeFrame(scene, model, frame, r);
  if (!c.fan) return nullptr;
  const Window& win = c.fan->window;
  const Futures& f = c.fan->futures;
  const int obs = (model ? model->Options().window : WindowOptions{}).obs_steps;
  std::vector<int16_t> cm;
  cm.reserve(static_cast<size_t>(f.agents) * (f.k + 2) * (f.pred_steps + 1) * 2);
  auto put = [&](float x, float y) {
    cm.push_back(static_cast<int16_t>(std::lround(x * 100.0f)));
    cm.push_back(static_cast<int16_t>(std::lround(y * 100.0f)));
  };
  for (int a = 0; a < f.agents; ++a) {
    const float x0 = win.Pos(a, obs - 1, 0), y0 = win.Pos(a, obs - 1, 1);
    for (int s = 0; s < f.k + 2; ++s) {
      put(x0, y0);
      for (int t = 0; t < f.pred_steps; ++t) {
        if (s < f.k) put(f.At(s, a, t, 0), f.At(s, a, t, 1));
        else if (s == f.k) put(f.MostLikely(a, t, 0), f.MostLikely(a, t, 1));
        else put(win.Pos(a, obs + t, 0), win.Pos(a, obs + t, 1));
      }
    }
  }
  nlohmann::json fan = {{"agents", win.ped_ids}, {"cm", Base64(cm.data(), cm.size() * sizeof(int16_t))}};
  if (predictions) fan["k"] = f.k;
  return fan;
}

nlohmann::json ViewOf(const SceneViewer& viewer, bool background) {
  const Camera& c = viewer.camera();
  std::vector<double> h(9);
  for (int i = 0; i < 9; ++i) h[i] = c.world_to_px.m(i / 3, i % 3);
  nlohmann::json v = {{"width", viewer.options().width}, {"height", viewer.options().height}, {"world_to_px", h}};
  if (background) {
    v["image_top_left"] = {c.image_top_left.x(), c.image_top_left.y()};
    v["image_size"] = {c.image_size.x(), c.image_size.y()};
  }
  return v;
}

}  // namespace

InspectorSummary WriteInspector(const InspectorOptions& o, const std::function<void(int, int)>& progress) {
  CheckUser(!o.data.empty() && !o.out.empty(), "inspect: --data and --out are required");
  CheckUser(!o.model_path.empty() || !o.predictions.empty(),
            "inspect: --model CKPT is required (or, for other predictors' forecasts alone, --predictions FILE)");
  CheckUser(!o.model_path.empty() || !o.effects, "--effects: what a mode does is a model's; give --model");
  CheckUser(std::filesystem::is_regular_file(o.data), "--data: " + o.data + " is not a trajectory file (one scene)");
  CheckUser(o.k >= 1 && o.k <= 100, "--k: expected 1 to 100 samples");
  CheckMinEffect(o.min_effect_m);
  CheckUser(o.min_effect_m <= 10, "--min-effect: expected 0 to 10 metres (the page's slider goes to 0.5)");
  // Without a model: the pedestrians and the predictions' fans, no edges (their modes are a model's).
  std::optional<Predictor> loaded_model;
  if (!o.model_path.empty()) loaded_model = Predictor::Load(o.model_path);
  const Predictor* model = loaded_model ? &*loaded_model : nullptr;
  CheckUser(!model || model->Options().UsesModes(), std::string("inspect: variant ") + (model ? Name(model->Options().variant) : "") + " has no modes");
  const WindowOptions window = model ? model->Options().window : WindowOptions{};
  const int modes = model ? model->Options().modes : 0;
  const Scene scene = LoadScene(o.data);
  std::vector<Predictions> predictions;
  for (const std::string& path : o.predictions) predictions.push_back(ReadPredictions(path));
  ViewOptions vo;
  vo.width = o.width;
  vo.height = o.height;
  vo.background = o.background;
  vo.homography = o.homography;
  vo.dim = o.dim;
  vo.size_from_image = !o.background.empty();
  vo.view = model ? View::kModes : View::kFan;
  const SceneViewer viewer(scene, model, vo);  // the renderer's own world-to-pixel mapping

  nlohmann::json j;
  j["version"] = 1;
  j["scene"] = scene.name;
  j["model"] = model ? nlohmann::json(o.model_path) : nlohmann::json(nullptr);
  j["step_s"] = scene.options.step_s;
  j["view"] = ViewOf(viewer, !o.background.empty());
  j["dim"] = o.dim;
  j["k"] = o.k;
  if (!predictions.empty()) {
    nlohmann::json sources = nlohmann::json::array();
    for (const Predictions& p : predictions)
      sources.push_back({{"name", std::filesystem::path(p.path).filename().string()}, {"k", p.k}});
    j["predictions"] = sources;
    j["predictions_single"] = o.single == SingleForecast::kSampleMean ? "their mean" : "its sample 0";
  }
  j["obs_steps"] = window.obs_steps;
  j["pred_steps"] = window.pred_steps;
  j["trail_steps"] = vo.trail_steps;
  std::vector<std::string> colors, names;
  for (int g = 0; g < modes; ++g) {
    colors.push_back(Hex(ModeColor(g)));
    names.push_back("mode " + std::to_string(g + 1));
  }
  // Each edge's effect as the model has it (its own mode against the neighbour left out), by step:
  // [agent, neighbour, final, away, along, side] in metres (null for along and side: the agent stands).
  std::map<int, nlohmann::json> effects_at;
  // Every edge's own effect (the modes table's effect_m), one pass of `effects` over the scene.
  OwnEffects own;
  const bool measured = model && HasEdgeEffects(*model);
  if (measured) {
    EffectsOptions eo;
    ModeEffectsBuilder builder(modes, eo);
    ForEachEffectRowOfScene(*model, scene, eo, [&](const EffectRow& r) {
      own.Add(r);
      if (!o.effects) return;
      builder.Add(r);
      const EffectParts& e = r.effect.back();
      auto m = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(Fixed4(v)); };
      effects_at[(r.frame - scene.first_frame) / scene.options.frame_step].push_back(
          {r.agent, r.neighbor, m(e.final_m), m(e.away_m), m(e.along_m), m(e.side_m)});
    });
    const ModeEffects summary = builder.Finish();
    if (o.effects && summary.edges > 0) {
      for (int g = 0; g < modes; ++g) names[g] += " (by effect: " + summary.labels[g] + ")";
      j["effect_label_rule"] = kEffectLabelRule;
    }
  }
  j["effects_measured"] = measured;
  j["min_effect_m"] = o.min_effect_m;
  j["mode_colors"] = colors;
  j["mode_names"] = names;
  j["scenarios"] = kScenarioNames;
  j["interaction_types"] = kInteractionTypeNames;

  // Every step with someone present: its pedestrians and its edges, as the modes table has them.
  std::map<int, nlohmann::json> edges_at;  // step -> edges
  std::map<int, nlohmann::json> effect_at;  // step -> each edge's effect_m
  long edges = 0;
  // With other runs, each edge's consensus mode and (a ninth element) the share of runs that agree.
  std::vector<Predictor> loaded;
  for (const std::string& m : o.other_models) loaded.push_back(Predictor::Load(m));
  std::vector<const Predictor*> others;
  for (const Predictor& p : loaded) others.push_back(&p);
  std::unique_ptr<SceneRuns> runs;
  std::vector<double> agreement;
  size_t edge = 0;
  auto modes_at = [&](int step) {
    edge = 0;
    return runs ? ConsensusModesAtStep(*model, *runs, scene, step, nullptr, &agreement) : ModesAtStep(*model, scene, step);
  };
  if (!others.empty()) {
    runs = std::make_unique<SceneRuns>(MatchRuns(scene, *model, others, nullptr, o.min_agreement));
    j["runs"] = others.size() + 1;
    j["min_agreement"] = o.min_agreement;
    j["mean_agreement"] = std::round(runs->mean_agreement * 1e4) / 1e4;
  }
  if (model) ForEachModeRow(scene, modes_at, RelationOptions{}, [&](const ModeRow& r) {
    std::vector<double> p;
    for (float x : r.probs) p.push_back(std::round(x * 1e5) / 1e5);
    nlohmann::json e = {r.agent, r.neighbor, r.mode + 1, p, Fixed4(r.rel.distance_m), Fixed4(r.rel.rel_speed_mps),
                        static_cast<int>(r.rel.scenario), r.interaction};
    if (runs) e.push_back(std::round(agreement[edge] * 1e4) / 1e4);
    ++edge;
    edges_at[r.step].push_back(e);
    // Beside the edges, in their order: the effect as the modes table prints it, null without a window.
    if (measured) {
      const double m = own.At(r.step, r.agent, r.neighbor);
      effect_at[r.step].push_back(std::isnan(m) ? nlohmann::json(nullptr) : nlohmann::json(Fixed5(m)));
    }
    ++edges;
  });
  nlohmann::json frames = nlohmann::json::array();
  InspectorSummary summary;
  for (int step = 0; step < scene.num_steps; ++step) {
    if (progress) progress(step + 1, scene.num_steps);
    if (scene.present[step].empty()) continue;
    const int frame = scene.FrameOfStep(step);
    nlohmann::json peds = nlohmann::json::array();
    for (const Presence& p : scene.present[step]) {
      const Track& t = scene.tracks[p.track];
      peds.push_back({t.ped_id, Mm(t.pos_m[p.index].x()), Mm(t.pos_m[p.index].y())});
    }
    nlohmann::json f = {{"frame", frame}, {"step", step}, {"peds", peds}};
    f["edges"] = edges_at.count(step) ? edges_at[step] : nlohmann::json::array();
    if (effects_at.count(step)) f["effects"] = effects_at[step];
    if (measured) f["effect_m"] = effect_at.count(step) ? effect_at[step] : nlohmann::json::array();
    f["fan"] = model ? FanOf(model, scene, frame, o) : nlohmann::json(nullptr);
    if (!predictions.empty()) {
      f["fans"] = nlohmann::json::array();
      for (const Predictions& p : predictions) f["fans"].push_back(FanOf(model, scene, frame, o, &p));
    }
    summary.windows += !f["fan"].is_null() || (!model && !f["fans"].front().is_null());
    frames.push_back(std::move(f));
  }
  j["frames"] = frames;
  summary.frames = static_cast<long>(frames.size());
  summary.edges = edges;

  OutputFolder folder(o.out);  // the page and its data land together or not at all
  if (!o.background.empty()) {
    const std::string image = viewer.backdrop()->image_path;
    const std::string name = "background" + std::filesystem::path(image).extension().string();
    WriteFileAtomically(folder.File(name), ReadWholeFile(image, "the background image"));
    j["view"]["image"] = name;
  }
  // A script, not JSON: a page opened from disk may load scripts but not fetch files.
  WriteFileAtomically(folder.File("data.js"), "window.MODESCOPE_INSPECT = " + j.dump() + ";\n");
  for (const char* page : {"index.html", "inspect.js", "inspect.css"})
    WriteFileAtomically(folder.File(page), ReadWholeFile(o.page_dir + "/" + page, "the inspector page"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder.path()))
    if (e.is_regular_file()) summary.bytes += static_cast<long>(e.file_size());
  folder.Commit();
  return summary;
}

}  // namespace modescope
