// `report`: one self-contained HTML page (figures beside it) gathering the
// audit, accuracy with baselines, mode statistics and charts, views of
// high-interaction frames, the neighbourhood comparison and a video.
#include <algorithm>
#include <cstdio>
#include <cxxopts.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "analysis/audit.h"
#include "analysis/frame_modes.h"
#include "analysis/mode_stats.h"
#include "analysis/mode_table.h"
#include "analysis/neighborhood_compare.h"
#include "analysis/rule_accuracy.h"
#include "analysis/rate_reduction_check.h"
#include "model/atomic_file.h"
#include "model/baselines.h"
#include "model/evaluate.h"
#include "model/user_error.h"
#include "renderer/image_sink.h"
#include "renderer/video_sink.h"
#include "viewer/commands.h"
#include "viewer/gallery.h"
#include "viewer/scene_view.h"
#include "viewer/stats_charts.h"

namespace modescope {
namespace {

std::string F3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

// Converts the Markdown tables written by WriteModeStats into HTML tables; other lines become paragraphs.
std::string MarkdownTablesToHtml(const std::string& md) {
  std::ostringstream h;
  std::stringstream ss(md);
  bool in_table = false;
  for (std::string line; std::getline(ss, line);) {
    if (line.rfind("|", 0) == 0) {
      if (line.find("---") != std::string::npos) continue;
      if (!in_table) h << "<table>\n";
      in_table = true;
      h << "<tr>";
      std::stringstream cells(line.substr(1));
      for (std::string cell; std::getline(cells, cell, '|');) h << "<td>" << Escape(cell) << "</td>";
      h << "</tr>\n";
      continue;
    }
    if (in_table) h << "</table>\n";
    in_table = false;
    if (line.rfind("## ", 0) == 0) h << "<h3>" << Escape(line.substr(3)) << "</h3>\n";
    else if (line.rfind("# ", 0) == 0) continue;
    else if (!line.empty()) h << "<p>" << Escape(line) << "</p>\n";
  }
  if (in_table) h << "</table>\n";
  return h.str();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

int RunReport(int argc, char** argv) {
  cxxopts::Options opts("modescope report", "A self-contained HTML report of a model on a set's test split.");
  std::string model_path, set = "zara1", out, data_root = AssetsDir() + "/data/eth_ucy";
  std::string background;
  float dim = 0.3f;
  int k = 20, views = 4;
  uint64_t seed = 1;
  opts.add_options()
      ("model", "checkpoint", cxxopts::value(model_path))
      ("set", "eth, hotel, univ, zara1 or zara2", cxxopts::value(set)->default_value("zara1"))
      ("out", "output folder (index.html and its figures)", cxxopts::value(out))
      ("k", "samples for ADE/FDE and fans", cxxopts::value(k)->default_value("20"))
      ("views", "high-interaction frames to show", cxxopts::value(views)->default_value("4"))
      ("seed", "sampling seed", cxxopts::value(seed)->default_value("1"))
      ("data-root", "folder holding the sets", cxxopts::value(data_root))
      ("background", "scene: views, gallery and video on the set's shipped camera image", cxxopts::value(background))
      ("dim", "how much the photo is faded toward white, 0 .. 1", cxxopts::value(dim)->default_value("0.3"))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << "\nExample: modescope report --model assets/models/zara1-v1.pt --set zara1 --out report/\n";
    return 0;
  }
  CheckUser(!model_path.empty() && !out.empty(), "report: --model and --out are required");
  CheckUser(background.empty() || background == "scene", "--background: the report takes scene (the set's shipped camera)");
  CheckUser(dim >= 0 && dim <= 1, "--dim: expected 0 (the photo as is) .. 1 (white)");
  SetComputeThreads(1);
  const Predictor model = Predictor::Load(model_path);
  const std::string test_dir = data_root + "/" + set + "/test";
  CheckUser(std::filesystem::is_directory(test_dir), "--set: no folder " + test_dir);
  std::filesystem::create_directories(out);
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>modescope report: " << Escape(set)
       << "</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
          "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
          "img{max-width:100%;border:1px solid #ddd;margin:4px 0}</style></head><body>\n"
       << "<h1>modescope report: " << Escape(set) << "</h1>\n<p>Model <code>" << Escape(model_path) << "</code>, trained on "
       << Escape(model.Info().train_set) << ", checkpoint of epoch " << model.Info().epoch << " (variant "
       << Escape(model.Options().variant) << ", neighbourhood " << model.Options().neighborhood.ToString()
       << ", sampled offsets' sigma scaled by " << model.Options().sample_sigma_scale << ").</p>\n";

  // 1. Audit summary of the test split.
  std::cerr << "report: audit\n";
  const AuditReport audit = Audit({test_dir});
  const std::string audit_md = FormatAuditMarkdown(audit);
  html << "<h2>Data: " << Escape(test_dir) << "</h2>\n" << MarkdownTablesToHtml(audit_md.substr(0, audit_md.find("## Per split")));

  // 2. Accuracy with baselines.
  std::cerr << "report: accuracy\n";
  const std::vector<Window> windows = BuildFolderWindows(test_dir, model.Options().window);
  std::vector<const Window*> ptrs;
  const std::vector<Scene> scenes = LoadScenes(test_dir);
  for (const Window& w : windows) ptrs.push_back(&w);
  const Metrics m = Evaluate(model, windows, k, seed);
  std::vector<Futures> cv, kf;
  const WindowOptions& wo = model.Options().window;
  for (const Window& w : windows) {
    cv.push_back(PredictConstantVelocity(w, wo.obs_steps, wo.pred_steps));
    kf.push_back(PredictKalman(w, wo.obs_steps, wo.pred_steps));
  }
  const std::vector<Futures> cvs =
      PredictSampledConstantVelocity(windows, wo.obs_steps, wo.pred_steps, k, kHeadingSigmaDeg, seed);
  const Metrics mcv = ScoreFutures(ptrs, cv, wo.obs_steps), mkf = ScoreFutures(ptrs, kf, wo.obs_steps);
  const Metrics mcvs = ScoreFutures(ptrs, cvs, wo.obs_steps);
  html << "<h2>Accuracy (ADE / FDE in metres, " << m.windows << " windows, " << m.agents << " agents)</h2>\n<table>"
       << "<tr><th>method</th><th>best-of-" << k << " per pedestrian</th><th>best-of-" << k
       << " joint per window</th><th>K = 1</th></tr>\n"
       << "<tr><td>model</td><td>" << F3(m.ade_ped) << " / " << F3(m.fde_ped) << "</td><td>" << F3(m.ade_joint) << " / "
       << F3(m.fde_joint) << "</td><td>" << F3(m.ade_k1) << " / " << F3(m.fde_k1) << "</td></tr>\n"
       << "<tr><td>sampled constant velocity (heading &sigma; 25&deg;, Sch&ouml;ller et al. 2020)</td><td>"
       << F3(mcvs.ade_ped) << " / " << F3(mcvs.fde_ped) << "</td><td>" << F3(mcvs.ade_joint) << " / " << F3(mcvs.fde_joint)
       << "</td><td>" << F3(mcvs.ade_k1) << " / " << F3(mcvs.fde_k1) << "</td></tr>\n"
       << "<tr><td>constant velocity</td><td colspan=3>" << F3(mcv.ade_ped) << " / " << F3(mcv.fde_ped) << "</td></tr>\n"
       << "<tr><td>Kalman filter</td><td colspan=3>" << F3(mkf.ade_ped) << " / " << F3(mkf.fde_ped) << "</td></tr></table>\n";

  // 3. Mode statistics and charts.
  std::cerr << "report: mode statistics\n";
  ModeStatsBuilder builder(model.Options().modes);
  std::vector<std::pair<long, std::pair<size_t, int>>> busy;  // (edges, (scene, frame))
  for (size_t si = 0; si < scenes.size(); ++si) {
    int frame = -1;
    long edges = 0;
    ForEachModeRow(model, scenes[si], nullptr, RelationOptions{}, [&](const ModeRow& r) {
      if (r.frame != frame) {
        if (frame >= 0) busy.push_back({edges, {si, frame}});
        frame = r.frame;
        edges = 0;
      }
      ++edges;
      builder.Add(r);
    });
    if (frame >= 0) busy.push_back({edges, {si, frame}});
  }
  const ModeStats stats = builder.Finish();
  WriteModeStats(stats, out);
  WriteStatsCharts(stats, out);
  html << "<h2>What the modes mean and when they shift</h2>\n"
       << "<p>Whiskers and ranges: 95 % intervals from a bootstrap over whole agent-neighbour tracks; labels only "
          "where those intervals support them (rule under the first table).</p>\n"
       << "<img src=\"scenario_modes.png\" alt=\"mode distribution per scenario\">\n"
       << "<img src=\"interaction_modes.png\" alt=\"mode distribution per TrajNet++ interaction type\">\n"
       << (std::filesystem::exists(out + "/shifts.png") ? "<img src=\"shifts.png\" alt=\"mode shifts\">\n" : "")
       << "<img src=\"timeline.png\" alt=\"mode shares over time\">\n"
       << MarkdownTablesToHtml(ReadText(out + "/stats.md"));

  // 3a. Beside Fig. 5: does the social loss see this partition? (rate-check)
  std::cerr << "report: rate check\n";
  {
    RateCheckOptions ro;
    ro.eps2 = model.Options().eps2;
    ro.seed = seed;
    const RateCheck rc = CheckRateReduction(model, scenes, nullptr, ro);
    WriteFileAtomically(out + "/rate-check.json", ToJson(rc));
    html << "<h3>Does the social loss see the partition?</h3>\n<p>Per test step, the coding-rate reduction of the "
            "model's own modes against random partitions with the same mode counts (<code>modescope rate-check</code>, "
            "<a href=\"rate-check.json\">rate-check.json</a>).</p>\n"
         << MarkdownTablesToHtml(ToMarkdown(rc));
  }

  // 3b. The mode gallery: per mode, the edges the model is most sure of.
  std::cerr << "report: gallery\n";
  {
    GalleryOptions go;
    go.per_mode = 6;
    GallerySheetOptions so;
    so.tile_width = 360;
    so.tile_height = 240;
    so.cols = 3;
    so.background = background;
    so.dim = dim;
    const auto sheets = WriteGallery(model, scenes, out + "/gallery", go, so);
    html << "<h2>Mode gallery</h2>\n<p>For each mode, the " << go.per_mode
         << " edges the model is most sure of (at least " << go.min_gap_steps
         << " steps apart within a scene), agent-centred: the agent red, the edge's neighbour ringed "
            "(<a href=\"gallery/gallery.json\">gallery.json</a> lists them).</p>\n";
    for (const std::string& sheet : sheets) {
      const std::string name = std::filesystem::path(sheet).filename().string();
      html << "<p>" << Escape(name.substr(0, name.find('.'))) << "</p><img src=\"gallery/" << name << "\">\n";
    }
  }

  // 4. Views of the busiest frames that have a window (fans need 12 future steps).
  std::cerr << "report: views\n";
  std::sort(busy.rbegin(), busy.rend());
  ViewOptions vo;
  vo.view = "both";
  vo.k = k;
  vo.seed = seed;
  vo.background = background;
  vo.dim = dim;
  vo.size_from_image = !background.empty();
  vo.mode_names.clear();
  for (int g = 0; g < model.Options().modes; ++g) vo.mode_names.push_back("mode " + std::to_string(g + 1) + " (" + stats.labels[g] + ")");
  html << "<h2>High-interaction frames</h2>\n";
  int shown = 0;
  std::vector<int> used_frames;
  size_t busy_scene_of_first = 0;
  for (const auto& [edges, where] : busy) {
    if (shown >= views) break;
    const Scene& scene = scenes[where.first];
    const int frame = where.second;
    bool near_used = false;
    for (int f : used_frames) near_used |= std::abs(f - frame) < 200;
    if (near_used) continue;
    SceneViewer viewer(scene, model, vo);
    Image img;
    try {
      img = viewer.Render(frame);
    } catch (const UserError&) {
      continue;  // no window ends here
    }
    const std::string name = "view-" + scene.name.substr(0, scene.name.find('.')) + "-" + std::to_string(frame) + ".png";
    WriteImage(out + "/" + name, img);
    html << "<p>" << Escape(scene.name) << ", frame " << frame << ": " << edges << " edges</p><img src=\"" << name << "\">\n";
    if (used_frames.empty()) busy_scene_of_first = where.first;
    used_frames.push_back(frame);
    ++shown;
  }

  // 5. Neighbourhood rules.
  std::cerr << "report: neighbourhoods\n";
  std::vector<Neighborhood> rules = {Neighborhood::Parse("radius:4"), Neighborhood::Parse("voronoi"),
                                     Neighborhood::Parse("voronoi+radius:4")};
  const auto cmp = CompareNeighborhoods(scenes, rules, &model);
  const auto acc = AccuracyUnderRules(model, windows, rules, k, seed, &m);
  html << "<h2>Neighbourhood rules</h2>\n<table><tr><th>rule</th><th>edges</th><th>neighbours per agent</th><th>Jaccard "
          "with radius:4</th>";
  for (int g = 0; g < model.Options().modes; ++g) html << "<th>mode " << g + 1 << "</th>";
  html << "<th>ADE/FDE per ped.</th><th>ADE/FDE joint</th></tr>\n";
  for (size_t i = 0; i < cmp.size(); ++i) {
    const RuleSummary& r = cmp[i];
    long total = 0;
    for (long c : r.mode_counts) total += c;
    html << "<tr><td>" << r.rule << "</td><td>" << r.edges << "</td><td>" << F3(r.neighbors_per_agent) << "</td><td>"
         << F3(r.jaccard_with_first) << "</td>";
    for (long c : r.mode_counts) html << "<td>" << F3(total ? 100.0 * c / total : 0) << "%</td>";
    const Metrics& am = acc[i].metrics;
    html << "<td>" << F3(am.ade_ped) << " / " << F3(am.fde_ped) << "</td><td>" << F3(am.ade_joint) << " / "
         << F3(am.fde_joint) << "</td></tr>\n";
  }
  html << "</table>\n";
  if (!used_frames.empty()) {
    // The busiest view again, with the Voronoi cells and the Voronoi rule's edges.
    ViewOptions vc = vo;
    vc.view = "edges";
    vc.cells = true;
    vc.neighborhood = "voronoi";
    const Scene& scene = scenes[busy_scene_of_first];
    SceneViewer viewer(scene, model, vc);
    WriteImage(out + "/voronoi-cells.png", viewer.Render(used_frames.front()));
    html << "<p>Voronoi cells of " << Escape(scene.name) << " at frame " << used_frames.front()
         << ", with every agent's Voronoi edges in the mode of its owner:</p><img src=\"voronoi-cells.png\">\n";
  }

  // 6. A short video of the first test scene.
  std::cerr << "report: video\n";
  {
    ViewOptions v2 = vo;
    v2.view = "edges";
    v2.width = 960;
    v2.height = 540;
    SceneViewer viewer(scenes[0], model, v2);
    const auto frames = viewer.BusyFrames();
    VideoSink sink(out + "/edges.mp4", 10, viewer.options().width, viewer.options().height);
    for (size_t i = 0; i < std::min<size_t>(frames.size(), 150); ++i) sink.Write(viewer.Render(frames[i], false));
    sink.Close();
  }
  html << "<h2>Video</h2>\n<p><a href=\"edges.mp4\">edges.mp4</a>: every agent's mode edges, first 150 frames of "
       << Escape(scenes[0].name) << ".</p>\n"
       // A browser check (scripts/check_report.sh) reads data-missing: images that failed to load.
       << "<script>window.addEventListener('load',()=>{const bad=[...document.images].filter(i=>!i.complete||"
          "i.naturalWidth===0);document.body.dataset.missing=bad.length;});</script>\n</body></html>\n";
  WriteFileAtomically(out + "/index.html", html.str());
  std::cerr << "report: -> " << out << "/index.html\n";
  return 0;
}

}  // namespace modescope
