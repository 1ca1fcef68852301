// The mode gallery: candidates from every edge, the choice (analysis/mode_gallery.h),
// one agent-centred tile per edge with its caption, one contact sheet per mode.
#include "viewer/gallery.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "analysis/edges_that_matter.h"
#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/user_error.h"
#include "renderer/image_sink.h"
#include "viewer/scene_view.h"

namespace modescope {

std::string GalleryCaption(const GalleryEdge& e) {
  char buf[200];
  // With the effect the line has one more field: the words that only repeat the units go.
  if (!std::isnan(e.row.effect_m)) {
    std::snprintf(buf, sizeof buf, "scenario %s, %.2f m, %.2f m/s, p %.3f, effect %.0f cm", Name(e.row.rel.scenario),
                  e.row.rel.distance_m, e.row.rel.rel_speed_mps, e.confidence, 100 * e.row.effect_m);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "scenario %s  %.2f m  rel. %.2f m/s  p = %.3f", Name(e.row.rel.scenario),
                e.row.rel.distance_m, e.row.rel.rel_speed_mps, e.confidence);
  return buf;
}

std::vector<std::string> WriteGallery(const Predictor& model, const std::vector<Scene>& scenes, const std::string& dir,
                                      const GalleryOptions& go, const GallerySheetOptions& so,
                                      const std::vector<const Predictor*>& others, double min_agreement,
                                      const std::vector<OwnEffects>* given_own) {
  CheckUser(model.Options().UsesModes(), std::string("gallery: variant ") + Name(model.Options().variant) + " has no modes");
  const int g = model.Options().modes;
  std::vector<GalleryEdge> candidates;
  std::map<std::string, SceneRuns> runs;  // per scene name, with several runs
  const bool by_effect = so.min_effect_m > 0 && HasEdgeEffects(model);
  long weak = 0;
  CheckUser(!given_own || given_own->size() == scenes.size(), "gallery: one set of own effects per scene expected");
  for (size_t si = 0; si < scenes.size(); ++si) {
    const Scene& scene = scenes[si];
    // With --min-effect, each edge's own effect, and only the edges that matter are candidates.
    const OwnEffects measured = by_effect && !given_own ? OwnEffectsOfScene(model, scene) : OwnEffects{};
    const OwnEffects& own = given_own ? (*given_own)[si] : measured;
    auto add = [&](const ModeRow& r) {
      ModeRow row = r;
      if (by_effect) {
        row.effect_m = own.At(r.step, r.agent, r.neighbor);
        if (!(row.effect_m >= so.min_effect_m)) return void(++weak);  // NaN (no window) too
      }
      candidates.push_back({row, r.probs[r.mode]});
    };
    if (others.empty()) {
      ForEachModeRow(model, scene, nullptr, RelationOptions{}, add);
      continue;
    }
    const SceneRuns& sr = runs[scene.name] = MatchRuns(scene, model, others, nullptr, min_agreement);
    std::vector<double> agreement;  // of the step ForEachModeRow is in, per edge
    size_t edge = 0;
    auto consensus_at = [&](int step) {
      edge = 0;
      return ConsensusModesAtStep(model, sr, scene, step, nullptr, &agreement);
    };
    ForEachModeRow(scene, consensus_at, RelationOptions{}, [&](const ModeRow& r) {
      if (agreement[edge++] >= min_agreement - 1e-9) add(r);
    });
  }
  if (by_effect)
    std::fprintf(stderr, "gallery: %ld edges left out, their effect under %.3f m or unmeasured (--min-effect)\n", weak,
                 so.min_effect_m);
  CheckUser(!candidates.empty(), by_effect       ? "gallery: no edge moves the forecast by --min-effect (lower it)"
                                 : others.empty() ? "gallery: no edges in the data"
                                                  : "gallery: no edge on which the runs agree (lower --min-agreement)");
  const auto chosen = SelectGallery(std::move(candidates), g, go);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  CheckUser(std::filesystem::is_directory(dir), dir + ": cannot create output folder");
  std::map<std::string, const Scene*> by_name;
  for (const Scene& s : scenes) by_name[s.name] = &s;

  const int tw = so.tile_width, th = so.tile_height, caption_h = std::max(24, th / 9);
  std::unique_ptr<RasterCanvas> caption;
  caption = std::make_unique<RasterCanvas>(tw, caption_h);
  std::vector<std::string> written;
  nlohmann::json index = nlohmann::json::array();
  for (int m = 0; m < g; ++m) {
    const int n = static_cast<int>(chosen[m].size());
    const std::string path = dir + "/mode" + std::to_string(m + 1) + ".png";
    if (n == 0) {
      std::fprintf(stderr, "gallery: mode %d has no edges; no sheet\n", m + 1);
      continue;
    }
    const int cols = std::min(so.cols, n), rows = (n + cols - 1) / cols;
    const bool titled = m < static_cast<int>(so.effect_labels.size());
    const int title_h = titled ? caption_h : 0;
    Image sheet(tw * cols, (th + caption_h) * rows + title_h);
    std::fill(sheet.rgba.begin(), sheet.rgba.end(), 255);
    if (titled) {
      RasterCanvas title(tw * cols, title_h);
      title.Clear({1, 1, 1, 1});
      title.DrawText("mode " + std::to_string(m + 1) + " by effect: " + so.effect_labels[m] + "   (modescope effects)",
                     {caption_h * 0.3f, caption_h * 0.7f}, caption_h * 0.55f, Color::Rgb(30, 30, 30));
      const Image t = title.Finish();
      std::copy(t.rgba.begin(), t.rgba.end(), sheet.rgba.begin());
    }
    for (int i = 0; i < n; ++i) {
      const GalleryEdge& e = chosen[m][i];
      ViewOptions vo;
      vo.view = View::kModes;
      vo.width = tw;
      vo.height = th;
      vo.agent = e.row.agent;
      vo.highlight = e.row.neighbor;
      vo.follow_m = so.span_m;
      vo.background = so.background;
      vo.homography = so.homography;
      vo.dim = so.dim;
      vo.min_effect_m = so.min_effect_m;
      const Scene& scene = *by_name.at(e.row.scene);
      SceneViewer viewer(scene, model, vo);
      if (!others.empty()) viewer.SetRuns(&runs.at(scene.name));
      const Image tile = viewer.Render(e.row.frame);
      caption->Clear({1, 1, 1, 1});
      const float size = caption_h * 0.5f;
      caption->DrawText(GalleryCaption(e), {caption_h * 0.3f, caption_h * 0.68f}, size, Color::Rgb(30, 30, 30));
      const Image text = caption->Finish();
      const int x0 = (i % cols) * tw, y0 = title_h + (i / cols) * (th + caption_h);
      for (int y = 0; y < th; ++y) std::copy_n(tile.Pixel(0, y), tw * 4, sheet.Pixel(x0, y0 + y));
      for (int y = 0; y < caption_h; ++y) std::copy_n(text.Pixel(0, y), tw * 4, sheet.Pixel(x0, y0 + th + y));
      index.push_back({{"mode", m + 1}, {"rank", i + 1}, {"scene", e.row.scene}, {"frame", e.row.frame},
                       {"agent", e.row.agent}, {"neighbor", e.row.neighbor}, {"probability", e.confidence},
                       {"scenario", Name(e.row.rel.scenario)}, {"distance_m", e.row.rel.distance_m},
                       {"rel_speed_mps", e.row.rel.rel_speed_mps}});
      if (titled) index.back()["mode_by_effect"] = so.effect_labels[m];
      if (!std::isnan(e.row.effect_m)) index.back()["effect_m"] = e.row.effect_m;
    }
    WriteImage(path, sheet);
    written.push_back(path);
    // The sheet's own name: `dir` may be a staging folder that is renamed once everything is written.
    std::fprintf(stderr, "gallery: mode %d: %d edges -> mode%d.png\n", m + 1, n, m + 1);
  }
  WriteFileAtomically(dir + "/gallery.json", index.dump(2) + "\n");
  return written;
}

void GalleryJob::Check() {
  CheckUser(!models.empty() && !data.empty() && !out.empty(), "gallery: --model, --data and --out are required");
  CheckUser(min_agreement > 0 && min_agreement <= 1, "--min-agreement: expected a share in (0, 1]");
  CheckUser(models.size() >= 2 || !min_agreement_given, "--min-agreement: needs several --model runs");
  const ViewOptions sized = SizedView(size, so.dim, so.background, so.homography);
  so.tile_width = sized.width;
  so.tile_height = sized.height;
  CheckUser(so.cols >= 1 && so.cols <= 12, "--cols: expected 1 to 12 tiles per row");
  CheckUser(so.span_m > 0, "--span: expected a positive number of metres");
  CheckMinEffect(so.min_effect_m);
  go.Check();
}

void MakeGallery(GalleryJob job) {
  job.Check();
  const Predictor model = Predictor::Load(job.models[0]);
  std::vector<Predictor> loaded;
  for (size_t m = 1; m < job.models.size(); ++m) loaded.push_back(Predictor::Load(job.models[m]));
  std::vector<const Predictor*> others;
  for (const Predictor& p : loaded) others.push_back(&p);
  const std::vector<Scene> scenes = LoadScenes(job.data);
  std::vector<OwnEffects> own;  // with effects, from the same pass, for the gallery's min_effect_m
  if (job.effects) {
    std::fprintf(stderr, "gallery: effects of every edge (modescope effects)\n");
    const ModeEffects e = MeasureModeEffects(model, scenes, EffectsOptions{}, {}, &own);
    CheckUser(e.edges > 0, "--effects: no edge of the data is in a full window");
    job.so.effect_labels = e.labels;
  }
  OutputFolder folder(job.out);  // the sheets and their index land together or not at all
  WriteGallery(model, scenes, folder.path(), job.go, job.so, others, job.min_agreement, own.empty() ? nullptr : &own);
  folder.Commit();
}

}  // namespace modescope
