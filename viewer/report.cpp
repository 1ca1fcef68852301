#include "viewer/report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "analysis/audit.h"
#include "analysis/edges_that_matter.h"
#include "analysis/html.h"
#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_outcomes.h"
#include "analysis/mode_stats.h"
#include "analysis/mode_table.h"
#include "analysis/neighborhood_compare.h"
#include "analysis/rate_reduction_check.h"
#include "analysis/rule_accuracy.h"
#include "analysis/social_share.h"
#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/user_error.h"
#include "model/data/baselines.h"
#include "model/evaluate.h"
#include "model/data/predictions/predictions.h"
#include "model/provenance.h"
#include "renderer/figure_file.h"
#include "renderer/image_sink.h"
#include "renderer/video_sink.h"
#include "viewer/effects_figure.h"
#include "viewer/gallery.h"
#include "viewer/inspector.h"
#include "viewer/scene_view.h"
#include "viewer/stats_charts.h"

namespace modescope {
namespace {

// What every section reads: the model, the split, where to write, the page so far.
struct Report {
  const ReportOptions& o;
  const Predictor& model;
  const std::vector<Scene>& scenes;
  const std::vector<Window>& windows;
  std::string dir;  // the staging folder
  std::ostringstream html;
  // Every edge's effects, measured once (EffectsPass) for the statistics, the effects section and
  // the gallery: the summary, and each scene's own effects in scene order.
  ModeEffects effects;
  std::vector<OwnEffects> own;
};

// A busy frame: how many edges it has, and where it is (scene index, frame id).
struct BusyFrame {
  long edges;
  size_t scene;
  int frame;
  bool operator<(const BusyFrame& b) const { return std::tie(edges, scene, frame) < std::tie(b.edges, b.scene, b.frame); }
};

std::string F3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string Percent1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string Pair(double a, double b) { return F3(a) + " / " + F3(b); }

void Header(Report& r) {
  const ModelOptions& mo = r.model.Options();
  r.html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>modescope report: " << EscapeHtml(r.o.set_name)
         << "</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
            "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
            "img{max-width:100%;border:1px solid #ddd;margin:4px 0}</style></head><body>\n"
         << "<h1>modescope report: " << EscapeHtml(r.o.set_name) << "</h1>\n<p>Model <code>" << EscapeHtml(r.o.model_path)
         << "</code>, trained on " << EscapeHtml(r.model.Info().train_set) << ", checkpoint of epoch " << r.model.Info().epoch
         << " (variant " << EscapeHtml(Name(mo.variant)) << ", neighbourhood " << mo.neighborhood.ToString()
         << ", sampled offsets' sigma scaled by " << mo.sample_sigma_scale << ").</p>\n";
  // What made the checkpoint (model/provenance.h), and what made this report.
  const std::string& made = r.model.Info().provenance;
  r.html << "<details><summary>What made the model, and this report</summary>\n<p>The checkpoint: "
         << (made.empty() ? std::string("not recorded (trained before provenance existed)")
                          : "<pre>" + EscapeHtml(DescribeProvenance(ProvenanceFromJson(made, r.o.model_path), false)) +
                                "</pre>")
         << "</p>\n<p>This report:</p><pre>"
         << EscapeHtml(DescribeProvenance(CurrentProvenance("modescope report", {}), false)) << "</pre></details>\n";
}

void AuditSection(Report& r) {
  std::cerr << "report: audit\n";
  const std::string md = FormatAuditMarkdown(Audit({r.o.test_dir}));
  r.html << "<h2>Data: " << EscapeHtml(r.o.test_dir) << "</h2>\n" << MarkdownToHtml(md.substr(0, md.find("## Per split")));
}

// The model against the baselines on the same windows; returns the model's metrics (the
// neighbourhood section reuses them for the model's own rule).
Metrics AccuracySection(Report& r) {
  std::cerr << "report: accuracy\n";
  const int k = r.o.k;
  const WindowOptions& wo = r.model.Options().window;
  std::vector<const Window*> ptrs;
  std::vector<Futures> cv, kf;
  for (const Window& w : r.windows) {
    ptrs.push_back(&w);
    cv.push_back(PredictConstantVelocity(w, wo.obs_steps, wo.pred_steps));
    kf.push_back(PredictKalman(w, wo.obs_steps, wo.pred_steps));
  }
  // Evaluate's own draws (the same numbers), kept for the collisions; and the same with every
  // neighbour left out (eval --alone).
  const std::vector<Futures> drawn = SampleWindows(r.model, r.windows, k, r.o.seed);
  const std::vector<Futures> alone = SampleWindows(r.model, r.windows, k, r.o.seed, 64, kDefaultSingleForecast, NoEdges());
  const Metrics m = ScoreFutures(ptrs, drawn, wo.obs_steps);
  const std::vector<Futures> cvs = PredictSampledConstantVelocity(r.windows, wo.obs_steps, wo.pred_steps, k,
                                                                  kHeadingSigmaDeg, r.o.seed);
  const Metrics mcv = ScoreFutures(ptrs, cv, wo.obs_steps), mkf = ScoreFutures(ptrs, kf, wo.obs_steps);
  const Metrics mcvs = ScoreFutures(ptrs, cvs, wo.obs_steps), ma = ScoreFutures(ptrs, alone, wo.obs_steps);
  // Each forecast set's collisions, counted once: "Col-I / Col-II" of its single forecast or its samples.
  auto col = [](const CollisionRates& c, bool over_k) {
    return Percent1(100 * (over_k ? c.col1_k : c.col1)) + " / " + Percent1(100 * (over_k ? c.col2_k : c.col2));
  };
  const CollisionRates c_drawn = ScoreCollisions(ptrs, drawn, wo.obs_steps), c_alone = ScoreCollisions(ptrs, alone, wo.obs_steps);
  const CollisionRates c_cvs = ScoreCollisions(ptrs, cvs, wo.obs_steps), c_cv = ScoreCollisions(ptrs, cv, wo.obs_steps);
  const CollisionRates c_kf = ScoreCollisions(ptrs, kf, wo.obs_steps);
  const std::string K = std::to_string(k);
  r.html << "<h2>Accuracy (ADE / FDE in metres, " << m.windows << " windows, " << m.agents << " agents)</h2>\n<table>"
         << "<tr><th>method</th><th>best-of-" << K << " per pedestrian</th><th>best-of-" << K
         << " joint per window</th><th>K = 1 (the model's: " << Name(kDefaultSingleForecast)
         << ")</th><th>Col-I / Col-II, K = 1 (%)</th><th>Col-I / Col-II over the " << K << " samples (%)</th></tr>\n"
         << "<tr><td>model</td><td>" << Pair(m.ade_ped, m.fde_ped) << "</td><td>" << Pair(m.ade_joint, m.fde_joint)
         << "</td><td>" << Pair(m.ade_k1, m.fde_k1) << "</td><td>" << col(c_drawn, false) << "</td><td>" << col(c_drawn, true)
         << "</td></tr>\n"
         << "<tr><td>the model, every neighbour left out</td><td>" << Pair(ma.ade_ped, ma.fde_ped) << "</td><td>"
         << Pair(ma.ade_joint, ma.fde_joint) << "</td><td>" << Pair(ma.ade_k1, ma.fde_k1) << "</td><td>"
         << col(c_alone, false) << "</td><td>" << col(c_alone, true) << "</td></tr>\n"
         << "<tr><td>sampled constant velocity (heading &sigma; " << kHeadingSigmaDeg
         << "&deg;, Sch&ouml;ller et al. 2020)</td><td>" << Pair(mcvs.ade_ped, mcvs.fde_ped) << "</td><td>"
         << Pair(mcvs.ade_joint, mcvs.fde_joint) << "</td><td>" << Pair(mcvs.ade_k1, mcvs.fde_k1) << "</td><td>"
         << col(c_cvs, false) << "</td><td>" << col(c_cvs, true) << "</td></tr>\n"
         << "<tr><td>constant velocity</td><td colspan=3>" << Pair(mcv.ade_ped, mcv.fde_ped) << "</td><td colspan=2>"
         << col(c_cv, false) << "</td></tr>\n"
         << "<tr><td>Kalman filter</td><td colspan=3>" << Pair(mkf.ade_ped, mkf.fde_ped) << "</td><td colspan=2>"
         << col(c_kf, false) << "</td></tr>\n";
  // Other predictors' samples on the same windows, K = 1 their sample 0.
  for (const std::string& path : r.o.predictions) {
    const MatchedPredictions mp = MatchPredictions(ReadPredictions(path), r.windows, wo.obs_steps, wo.pred_steps, false);
    const Metrics pm = ScoreFutures(mp.windows, mp.futures, wo.obs_steps);
    const CollisionRates pc = ScoreCollisions(mp.windows, mp.futures, wo.obs_steps);
    r.html << "<tr><td>" << EscapeHtml(std::filesystem::path(path).filename().string()) << " (predictions, K = " << pm.k
           << ")</td><td>" << Pair(pm.ade_ped, pm.fde_ped) << "</td><td>" << Pair(pm.ade_joint, pm.fde_joint) << "</td><td>"
           << Pair(pm.ade_k1, pm.fde_k1) << "</td><td>" << col(pc, false) << "</td><td>" << col(pc, true)
           << "</td></tr>\n";
  }
  const SocialShare share = MeasureSocialShare(ptrs, drawn, alone, wo.obs_steps);
  char diff[160];
  std::snprintf(diff, sizeof diff, "%+.3f m [%+.3f, %+.3f] per pedestrian best-of-%d, %+.3f m [%+.3f, %+.3f] for K = 1",
                share.min_ade.diff, share.min_ade.ci.lo, share.min_ade.ci.hi, k, share.ade_k1.diff, share.ade_k1.ci.lo,
                share.ade_k1.ci.hi);
  r.html << "</table>\n<p>How much the neighbours matter: with every neighbour left out of every agent's edges (the "
            "model's own counterfactual, on the same draws) the ADE changes by "
         << diff << " (95 % intervals over " << share.blocks
         << " blocks of windows; <code>eval --alone</code>). Collisions as the TrajNet++ evaluator counts them: two "
            "forecasts (Col-I) or a forecast and another agent's true future (Col-II) within 0.2 m (two radii of 0.1 m) "
            "at a step or half-way between steps; the true futures collide with each other in "
         << Percent1(100 * c_drawn.truth) << " % of agent-windows.</p>\n";
  return m;
}

// Fig. 5 and the rest of `stats`, its charts, and the frames ranked by their edge count.
ModeStats StatsSection(Report& r, std::vector<BusyFrame>* busy) {
  std::cerr << "report: mode statistics\n";
  ModeStatsBuilder builder(r.model.Options().modes), matter(r.model.Options().modes);
  ModeOutcomesBuilder outcomes(r.model.Options().modes, BootstrapOptions{}, RelationOptions{}.standing_mps);
  EdgeEffectCounts counts;
  counts.min_effect_m = r.o.min_effect_m;
  const bool by_effect = r.o.min_effect_m > 0 && HasEdgeEffects(r.model);
  for (size_t si = 0; si < r.scenes.size(); ++si) {
    int frame = -1;
    long edges = 0;
    ForEachModeRow(r.model, r.scenes[si], nullptr, RelationOptions{}, [&](const ModeRow& modelled) {
      ModeRow row = modelled;
      if (by_effect) {
        row.effect_m = r.own[si].At(row.step, row.agent, row.neighbor);
        counts.Add(row.effect_m);
        if (counts.Matters(row.effect_m)) matter.Add(row);
      }
      if (row.frame != frame) {
        if (frame >= 0) busy->push_back({edges, si, frame});
        frame = row.frame;
        edges = 0;
      }
      ++edges;
      builder.Add(row);
      outcomes.Add(r.scenes[si], row);
    });
    if (frame >= 0) busy->push_back({edges, si, frame});
  }
  const ModeStats stats = builder.Finish();
  const ModeOutcomes followed = outcomes.Finish();
  std::string md = WriteModeStats(stats, r.dir) + "\n" + ToMarkdown(followed);
  if (by_effect) {
    const ModeStats on_matter = matter.Finish();
    std::filesystem::create_directories(r.dir + "/matter");
    WriteModeStats(on_matter, r.dir + "/matter");
    md += "\n" + SideBySideMarkdown(stats, on_matter, counts);
  }
  WriteFileAtomically(r.dir + "/outcomes.json", ToJson(followed));
  WriteStatsCharts(stats, r.dir);
  r.html << "<h2>What the modes mean and when they shift</h2>\n"
         << "<p>Whiskers and ranges: 95 % intervals from a bootstrap over whole agent-neighbour tracks; labels only "
            "where those intervals support them (rule under the first table).</p>\n"
         << "<img src=\"scenario_modes.png\" alt=\"mode distribution per scenario\">\n"
         << "<img src=\"interaction_modes.png\" alt=\"mode distribution per TrajNet++ interaction type\">\n"
         << (std::filesystem::exists(r.dir + "/shifts.png") ? "<img src=\"shifts.png\" alt=\"mode shifts\">\n" : "")
         << "<img src=\"timeline.png\" alt=\"mode shares over time\">\n"
         << MarkdownToHtml(md);
  return stats;
}

// Every edge's effects, once: what the statistics, the effects section and the gallery read.
void EffectsPass(Report& r) {
  std::cerr << "report: effects\n";
  EffectsOptions eo;
  eo.bootstrap.seed = r.o.seed;
  r.effects = MeasureModeEffects(r.model, r.scenes, eo, {}, &r.own);
}

// What each mode does to the forecast (`effects`): the figure, the tables, the labels by effect.
ModeEffects EffectsSection(Report& r) {
  const ModeEffects& e = r.effects;
  if (e.edges == 0) return e;
  WriteFileAtomically(r.dir + "/effects.json", ToJson(e));
  WriteFigure(r.dir + "/effects.png", 960, 600, 1.0f, [&](Canvas& c) { DrawEffectsFigure(c, e, "What each mode does"); });
  r.html << "<h2>What each mode does to the forecast</h2>\n<p>Every edge at a window's last observed step held in each "
            "mode, against the neighbour left out; the other agents keep the model's joint forecast "
            "(<code>modescope effects</code>, <a href=\"effects.json\">effects.json</a>, docs/MODEL.md).</p>\n"
         << "<img src=\"effects.png\" alt=\"each mode's mean effect in the agent's frame\">\n"
         << [&] {
              const std::string md = ToMarkdown(e);
              return MarkdownToHtml(md.substr(md.find("## How many edges matter")));
            }();
  return e;
}

// Beside Fig. 5: does the social loss see this partition? (rate-check)
void RateCheckSection(Report& r) {
  std::cerr << "report: rate check\n";
  RateCheckOptions ro;
  ro.eps2 = r.model.Options().eps2;
  ro.seed = r.o.seed;
  const RateCheck rc = CheckRateReduction(r.model, r.scenes, nullptr, ro);
  WriteFileAtomically(r.dir + "/rate-check.json", ToJson(rc));
  r.html << "<h3>Does the social loss see the partition?</h3>\n<p>Per test step, the coding-rate reduction of the "
            "model's own modes against random partitions with the same mode counts (<code>modescope rate-check</code>, "
            "<a href=\"rate-check.json\">rate-check.json</a>).</p>\n"
         << MarkdownToHtml(ToMarkdown(rc));
}

// Per mode, the edges the model is most sure of.
void GallerySection(Report& r) {
  std::cerr << "report: gallery\n";
  GalleryOptions go;
  go.per_mode = 6;
  GallerySheetOptions so;
  so.tile_width = 360;
  so.tile_height = 240;
  so.cols = 3;
  so.background = r.o.background;
  so.dim = r.o.dim;
  so.min_effect_m = r.o.min_effect_m;
  const auto sheets = WriteGallery(r.model, r.scenes, r.dir + "/gallery", go, so, {}, 1, &r.own);
  r.html << "<h2>Mode gallery</h2>\n<p>For each mode, the " << go.per_mode << " edges the model is most sure of "
         << (so.min_effect_m > 0 ? "among those that move the forecast by " + std::to_string(std::lround(so.min_effect_m * 100)) +
                                       " cm or more "
                                 : "")
         << "(at least "
         << go.min_gap_steps
         << " steps apart within a scene), agent-centred: the agent red, the edge's neighbour ringed "
            "(<a href=\"gallery/gallery.json\">gallery.json</a> lists them).</p>\n";
  for (const std::string& sheet : sheets) {
    const std::string name = std::filesystem::path(sheet).filename().string();
    r.html << "<p>" << EscapeHtml(name.substr(0, name.find('.'))) << "</p><img src=\"gallery/" << name << "\">\n";
  }
}

// What several runs of one recipe agree on: each test scene's edges in their consensus mode, the
// statistics of the unanimous edges, and the busiest frame drawn with the disagreed edges grey.
void ConsensusSection(Report& r, const std::vector<BusyFrame>& busy) {
  if (r.o.consensus_models.size() < 2) return;
  std::cerr << "report: consensus of " << r.o.consensus_models.size() << " runs\n";
  std::vector<Predictor> loaded;
  for (const std::string& m : r.o.consensus_models) loaded.push_back(Predictor::Load(m));
  std::vector<const Predictor*> others;
  for (size_t m = 1; m < loaded.size(); ++m) others.push_back(&loaded[m]);
  const Predictor& first = loaded[0];
  ModeStatsBuilder all(first.Options().modes), agreed(first.Options().modes);
  std::vector<SceneRuns> runs;
  long edges = 0, unanimous = 0, matter = 0, matter_unanimous = 0;
  const bool by_effect = r.o.min_effect_m > 0;
  for (const Scene& scene : r.scenes) {
    runs.push_back(MatchRuns(scene, first, others, nullptr, 1.0));
    // Each run's own effects: an edge matters when it does in every run.
    std::vector<OwnEffects> own;
    if (by_effect)
      for (const Predictor& run : loaded) own.push_back(OwnEffectsOfScene(run, scene));
    std::vector<double> agreement;
    size_t e = 0;
    auto modes_at = [&](int step) {
      e = 0;
      return ConsensusModesAtStep(first, runs.back(), scene, step, nullptr, &agreement);
    };
    ForEachModeRow(scene, modes_at, RelationOptions{}, [&](const ModeRow& row) {
      ++edges;
      all.Add(row);
      const bool same = agreement[e++] >= 1 - 1e-9;
      if (same) {
        ++unanimous;
        agreed.Add(row);
      }
      bool matters = by_effect;
      for (const OwnEffects& o : own) matters = matters && o.At(row.step, row.agent, row.neighbor) >= r.o.min_effect_m;
      matter += matters;
      matter_unanimous += matters && same;
    });
  }
  const std::string sub = r.dir + "/consensus";
  std::filesystem::create_directories(sub + "/agreed");
  WriteModeStats(all.Finish(), sub);
  const ModeStats on_agreed = agreed.Finish();
  const std::string md = WriteModeStats(on_agreed, sub + "/agreed");
  WriteStatsCharts(on_agreed, sub + "/agreed");
  r.html << "<h2>What the seeds agree on</h2>\n<p>" << r.o.consensus_models.size() << " runs of one recipe (";
  for (size_t m = 0; m < r.o.consensus_models.size(); ++m)
    r.html << (m ? ", " : "") << "<code>" << EscapeHtml(r.o.consensus_models[m]) << "</code>";
  r.html << "), each run's modes relabelled to the first's by <code>agree</code>'s best matching. They give the same "
            "mode to "
         << unanimous << " of " << edges << " test edges (" << Percent1(edges ? 100.0 * unanimous / edges : 0)
         << " %)"
         << (by_effect ? "; of the " + std::to_string(matter) + " edges that move the forecast by " +
                             std::to_string(std::lround(r.o.min_effect_m * 100)) + " cm or more in every run, " +
                             std::to_string(matter_unanimous) + " (" +
                             Percent1(matter ? 100.0 * matter_unanimous / matter : 0) + " %)"
                       : std::string())
         << ". A mode's colour means something a reader can check only on those edges: the view draws the "
            "others thin and grey, and the statistics below are of the unanimous edges in their consensus mode "
            "(<a href=\"consensus/stats.md\">all edges</a>, <a href=\"consensus/agreed/stats.md\">agreed</a>).</p>\n"
         << "<img src=\"consensus/agreed/scenario_modes.png\" alt=\"consensus modes per scenario, agreed edges\">\n";
  if (!busy.empty()) {
    const BusyFrame b = *std::max_element(busy.begin(), busy.end());
    ViewOptions vo;
    vo.view = View::kEdges;
    vo.background = r.o.background;
    vo.dim = r.o.dim;
    vo.size_from_image = !r.o.background.empty();
    SceneViewer viewer(r.scenes[b.scene], first, vo);
    viewer.SetRuns(&runs[b.scene]);
    WriteImage(sub + "/view.png", viewer.Render(b.frame));
    r.html << "<p>" << EscapeHtml(r.scenes[b.scene].name) << ", frame " << b.frame
           << ": consensus modes, edges the runs disagree on grey</p><img src=\"consensus/view.png\">\n";
  }
  r.html << MarkdownToHtml(md);
}

// The busiest frames that have a window (fans need 12 future steps), at least 200 frames apart;
// returns the frames shown, the first one's scene in *first_scene.
std::vector<int> ViewsSection(Report& r, const ViewOptions& vo, std::vector<BusyFrame> busy, size_t* first_scene) {
  std::cerr << "report: views\n";
  std::sort(busy.rbegin(), busy.rend());
  r.html << "<h2>High-interaction frames</h2>\n";
  std::vector<int> shown;
  for (const BusyFrame& b : busy) {
    if (static_cast<int>(shown.size()) >= r.o.views) break;
    if (std::any_of(shown.begin(), shown.end(), [&](int f) { return std::abs(f - b.frame) < 200; })) continue;
    const Scene& scene = r.scenes[b.scene];
    SceneViewer viewer(scene, r.model, vo);
    Image img;
    try {
      img = viewer.Render(b.frame);
    } catch (const UserError&) {
      continue;  // no window ends here
    }
    const std::string name = "view-" + scene.name.substr(0, scene.name.find('.')) + "-" + std::to_string(b.frame) + ".png";
    WriteImage(r.dir + "/" + name, img);
    r.html << "<p>" << EscapeHtml(scene.name) << ", frame " << b.frame << ": " << b.edges << " edges</p><img src=\"" << name
           << "\">\n";
    if (shown.empty()) *first_scene = b.scene;
    shown.push_back(b.frame);
  }
  return shown;
}

void NeighborhoodSection(Report& r, const Metrics& own, const ViewOptions& vo, const std::vector<int>& shown,
                         size_t first_scene) {
  std::cerr << "report: neighbourhoods\n";
  const std::vector<Neighborhood> rules = {Neighborhood::Parse("radius:4"), Neighborhood::Parse("voronoi"),
                                           Neighborhood::Parse("voronoi+radius:4")};
  const auto summary = CompareNeighborhoods(r.scenes, rules, &r.model);
  const auto accuracy = AccuracyUnderRules(r.model, r.windows, rules, r.o.k, r.o.seed, &own);
  r.html << "<h2>Neighbourhood rules</h2>\n" << MarkdownToHtml(NeighborhoodTableMarkdown(summary, accuracy));
  if (shown.empty()) return;
  // The busiest view again, with the Voronoi cells and the Voronoi rule's edges.
  ViewOptions vc = vo;
  vc.view = View::kEdges;
  vc.cells = true;
  vc.neighborhood = "voronoi";
  const Scene& scene = r.scenes[first_scene];
  SceneViewer viewer(scene, r.model, vc);
  WriteImage(r.dir + "/voronoi-cells.png", viewer.Render(shown.front()));
  r.html << "<p>Voronoi cells of " << EscapeHtml(scene.name) << " at frame " << shown.front()
         << ", with every agent's Voronoi edges in the mode of its owner:</p><img src=\"voronoi-cells.png\">\n";
}

// A short video of the first test scene.
void VideoSection(Report& r, const ViewOptions& vo) {
  std::cerr << "report: video\n";
  ViewOptions v2 = vo;
  v2.view = View::kEdges;
  v2.width = 960;
  v2.height = 540;
  SceneViewer viewer(r.scenes[0], r.model, v2);
  const auto frames = viewer.BusyFrames();
  VideoSink sink(r.dir + "/edges.mp4", 10, viewer.options().width, viewer.options().height);
  for (size_t i = 0; i < std::min<size_t>(frames.size(), 150); ++i) sink.Write(viewer.Render(frames[i], false));
  sink.Close();
  r.html << "<h2>Video</h2>\n<p><a href=\"edges.mp4\">edges.mp4</a>: every agent's mode edges, first 150 frames of "
         << EscapeHtml(r.scenes[0].name) << ".</p>\n";
}

// The interactive inspector of the first test scene, beside the report.
void InspectorSection(Report& r) {
  std::cerr << "report: inspector\n";
  InspectorOptions io;
  io.data = ListSceneFiles(r.o.test_dir).front();
  io.model_path = r.o.model_path;
  io.background = r.o.background;
  io.dim = r.o.dim;
  io.k = r.o.k;
  io.seed = r.o.seed;
  io.min_effect_m = r.o.min_effect_m;
  io.page_dir = r.o.inspector_page_dir;
  io.out = r.dir + "/inspect";
  WriteInspector(io);
  r.html << "<h2>Inspector</h2>\n<p><a href=\"inspect/index.html\">inspect/index.html</a>: "
         << EscapeHtml(r.scenes[0].name)
         << " to scrub frame by frame; click a pedestrian for its edges and sampled futures, hover an edge for its mode, "
            "probabilities, distance, scenario and TrajNet++ type (<code>modescope inspect</code>).</p>\n";
}

}  // namespace

void ReportOptions::Check() const {
  CheckUser(!model_path.empty() && !out.empty(), "report: --model and --out are required");
  CheckUser(std::filesystem::is_directory(test_dir), "--set: no folder " + test_dir);
  CheckUser(background.empty() || background == "scene", "--background: the report takes scene (the set's shipped camera)");
  CheckUser(dim >= 0 && dim <= 1, "--dim: expected 0 (the photo as is) .. 1 (white)");
  CheckUser(k >= 1, "--k: expected at least 1 sample");
  CheckUser(views >= 0, "--views: expected 0 or more frames");
  CheckMinEffect(min_effect_m);
}

void WriteReport(const ReportOptions& o) {
  o.Check();
  const Predictor model = Predictor::Load(o.model_path);
  const std::vector<Window> windows = BuildFolderWindows(o.test_dir, model.Options().window);
  const std::vector<Scene> scenes = LoadScenes(o.test_dir);
  OutputFolder folder(o.out);  // staged, published whole at the end: a failure leaves no half report
  Report r{o, model, scenes, windows, folder.path(), {}, {}, {}};
  Header(r);
  AuditSection(r);
  const Metrics own = AccuracySection(r);
  EffectsPass(r);
  std::vector<BusyFrame> busy;
  const ModeStats stats = StatsSection(r, &busy);
  const ModeEffects effects = EffectsSection(r);
  RateCheckSection(r);
  ConsensusSection(r, busy);
  GallerySection(r);
  ViewOptions vo;
  vo.view = View::kBoth;
  vo.k = o.k;
  vo.seed = o.seed;
  vo.background = o.background;
  vo.dim = o.dim;
  vo.size_from_image = !o.background.empty();
  vo.min_effect_m = o.min_effect_m;
  vo.mode_names.clear();
  for (int g = 0; g < model.Options().modes; ++g)
    vo.mode_names.push_back("mode " + std::to_string(g + 1) + " (" + stats.labels[g] +
                            (effects.edges > 0 ? "; by effect " + effects.labels[g] : "") + ")");
  size_t first_scene = 0;
  const std::vector<int> shown = ViewsSection(r, vo, busy, &first_scene);
  NeighborhoodSection(r, own, vo, shown, first_scene);
  VideoSection(r, vo);
  InspectorSection(r);
  // A browser check (scripts/check_report.sh) reads data-missing: images that failed to load.
  r.html << "<script>window.addEventListener('load',()=>{const bad=[...document.images].filter(i=>!i.complete||"
            "i.naturalWidth===0);document.body.dataset.missing=bad.length;});</script>\n</body></html>\n";
  WriteFileAtomically(r.dir + "/index.html", r.html.str());
  folder.Commit();
  std::cerr << "report: -> " << o.out << "/index.html\n";
}

}  // namespace modescope
