// `modes` (the per-edge modes table) and `stats` (what the modes mean and when they shift).
#include <unistd.h>

#include <cstdio>
#include <cxxopts.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "analysis/mode_stats.h"
#include "analysis/mode_table.h"
#include "analysis/reference_partition.h"
#include "model/atomic_file.h"
#include "model/user_error.h"
#include "viewer/commands.h"
#include "viewer/scene_flags.h"
#include "viewer/stats_charts.h"

namespace modescope {
namespace {

void AddRelationFlags(cxxopts::Options& opts, RelationOptions& r) {
  opts.add_options("Relations")
      ("close-m", "closer than this is close (scenarios A, B)", cxxopts::value(r.close_m)->default_value("2"))
      ("same-deg", "headings within this are the same direction; bearings within it are in front",
       cxxopts::value(r.same_deg)->default_value("45"))
      ("opposite-deg", "headings beyond this are opposite; bearings beyond it are behind",
       cxxopts::value(r.opposite_deg)->default_value("135"))
      ("standing-mps", "slower than this is standing", cxxopts::value(r.standing_mps)->default_value("0.1"));
}

// The reference partition instead of a model (--reference TRAIN): k-means fitted on TRAIN's edges.
struct ReferenceFlags {
  std::string fit;  // the data the k-means is fitted on
  uint64_t seed = 1;
  int modes = 3;
};

void AddReferenceFlags(cxxopts::Options& opts, ReferenceFlags& r) {
  opts.add_options("Reference partition (instead of --model; docs/MODES.md)")
      ("reference", "label the edges with k-means on the standardised edge descriptors [dp, dv], fitted on this file "
       "or folder (a training split)", cxxopts::value(r.fit))
      ("reference-seed", "the k-means seed", cxxopts::value(r.seed)->default_value("1"))
      ("reference-modes", "clusters (the models' mode count)", cxxopts::value(r.modes)->default_value("3"));
}

// Streams every edge of every scene under `data` to `row`, with a progress line per scene: a
// model's modes, or with reference.fit the reference partition's.
void StreamModes(const std::string& data, const std::string& model_path, const ReferenceFlags& reference,
                 const std::string& neighborhood, const RelationOptions& rel, const SceneOptions& scene_options,
                 int* modes, const std::function<void(const ModeRow&)>& row) {
  SetComputeThreads(1);
  std::unique_ptr<Predictor> model;
  ReferencePartition partition;
  Neighborhood rule;  // the model's own, radius:4 for the reference
  if (reference.fit.empty()) {
    model = std::make_unique<Predictor>(Predictor::Load(model_path));
    *modes = model->Options().modes;
    rule.kind = model->Options().neighborhood.kind;
    rule.radius_m = model->Options().neighborhood.radius_m;
  }
  if (!neighborhood.empty()) rule = Neighborhood::Parse(neighborhood);
  if (!model) {
    partition = FitReferencePartition(EdgeDescriptors(LoadScenes(reference.fit, scene_options), rule), reference.modes,
                                      reference.seed);
    *modes = reference.modes;
  }
  const auto files = ListSceneFiles(data);
  for (size_t i = 0; i < files.size(); ++i) {
    const Scene scene = LoadScene(files[i], scene_options);
    long edges = 0;
    auto modes_at = [&](int step) {
      return model ? ModesAtStep(*model, scene, step, &rule) : ReferenceModesAtStep(partition, scene, step, rule);
    };
    ForEachModeRow(scene, modes_at, rel, [&](const ModeRow& r) {
      ++edges;
      row(r);
    });
    std::fprintf(stderr, "modes: [%zu/%zu] %s: %ld edges\n", i + 1, files.size(), scene.name.c_str(), edges);
  }
}

}  // namespace

int RunModes(int argc, char** argv) {
  cxxopts::Options opts("modescope modes", "Per-edge modes for every step of a file or folder: one row per (step, "
                                           "agent, neighbour) with the mode probabilities and relation indicators.");
  std::string data, model, out, format = "csv", neighborhood;
  RelationOptions rel;
  SceneFlags scene;
  ReferenceFlags reference;
  AddSceneFlags(opts, scene);
  AddReferenceFlags(opts, reference);
  opts.add_options()
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("model", "checkpoint", cxxopts::value(model))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)", cxxopts::value(neighborhood))
      ("format", "csv or jsonl", cxxopts::value(format)->default_value("csv"))
      ("out", "output file", cxxopts::value(out))
      ("h,help", "show this help");
  AddRelationFlags(opts, rel);
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << "\nExamples:\n  modescope modes --data assets/data/eth_ucy/zara1/test --model "
                 "assets/models/zara1-v1.pt --out modes.csv\n"
                 "  modescope modes --data assets/data/eth_ucy/zara1/test --reference assets/data/eth_ucy/zara1/train "
                 "--reference-seed 1 --out reference.csv   (then stats --modes reference.csv)\n";
    return 0;
  }
  CheckUser(!data.empty() && !out.empty(), "modes: --data and --out are required");
  CheckUser(model.empty() != reference.fit.empty(), "modes: give --model FILE or --reference TRAIN (not both)");
  CheckUser(reference.modes >= 1, "--reference-modes: expected at least 1");
  CheckUser(format == "csv" || format == "jsonl", "--format: expected csv or jsonl, got \"" + format + "\"");
  rel.Check();
  const std::string tmp = TemporaryPathFor(out);
  std::ofstream file(tmp, std::ios::binary);
  CheckUser(static_cast<bool>(file), out + ": cannot write");
  int modes = 0;
  bool header = false;
  try {
    StreamModes(data, model, reference, neighborhood, rel, SceneOptionsOf(scene), &modes, [&](const ModeRow& r) {
      if (!header && format == "csv") file << ModeCsvHeader(modes);
      header = true;
      file << (format == "csv" ? ToCsv(r) : ToJsonLine(r));
    });
    if (!header && format == "csv") file << ModeCsvHeader(modes);
    file.close();
    CheckUser(static_cast<bool>(file), out + ": write failed");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  CommitTemporary(tmp, out);
  std::cerr << "modes: -> " << out << "\n";
  return 0;
}

int RunStats(int argc, char** argv) {
  cxxopts::Options opts("modescope stats", "Mode distribution per scenario A-D (paper Fig. 5), mode labels, mode "
                                           "transitions and what changes with them (Fig. 7), per-frame shares.");
  std::string modes_csv, data, model, out, neighborhood, format = "png";
  RelationOptions rel;
  StatsOptions so;
  SceneFlags scene;
  AddSceneFlags(opts, scene);
  opts.add_options()
      ("modes", "a table written by `modescope modes` (CSV)", cxxopts::value(modes_csv))
      ("resamples", "bootstrap resamples of whole agent-neighbour tracks (intervals)",
       cxxopts::value(so.bootstrap.resamples)->default_value("1000"))
      ("level", "confidence level of the intervals", cxxopts::value(so.bootstrap.level)->default_value("0.95"))
      ("permutations", "permutations of the association test (0: no test)", cxxopts::value(so.permutations)->default_value("1000"))
      ("seed", "seed of the bootstrap and permutation draws", cxxopts::value(so.bootstrap.seed)->default_value("1"))
      ("data", "or: trajectory file or folder (with --model)", cxxopts::value(data))
      ("model", "checkpoint", cxxopts::value(model))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)", cxxopts::value(neighborhood))
      ("out", "output folder", cxxopts::value(out))
      ("format", "charts as png, svg or pdf (vector graphics, text as text)", cxxopts::value(format)->default_value("png"))
      ("h,help", "show this help");
  AddRelationFlags(opts, rel);
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << "\nExamples:\n  modescope stats --modes modes.csv --out stats/\n"
                 "  modescope stats --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt --out stats/\n";
    return 0;
  }
  CheckUser(!out.empty(), "stats: --out DIR is required");
  CheckChartFormat(format);
  CheckUser(modes_csv.empty() != data.empty(), "stats: give --modes FILE, or --data with --model");
  rel.Check();
  so.Check();
  ModeStats stats;
  if (!modes_csv.empty()) {
    std::ifstream in(modes_csv);
    CheckUser(static_cast<bool>(in), modes_csv + ": cannot open for reading");
    std::string line;
    CheckUser(static_cast<bool>(std::getline(in, line)) && line.rfind("scene,step,frame,agent,neighbor,p1", 0) == 0,
              modes_csv + ":1: expected the header of a `modescope modes` CSV");
    int modes = 0;
    while (line.find(",p" + std::to_string(modes + 1) + ",") != std::string::npos) ++modes;
    CheckUser(modes >= 1, modes_csv + ":1: no probability columns p1, p2, ...");
    ModeStatsBuilder b(modes, so);
    // Rows carry their step: transitions join an edge's rows at consecutive steps.
    int lineno = 1;
    while (std::getline(in, line)) {
      ++lineno;
      if (line.empty()) continue;
      b.Add(ParseModeCsv(line, modes, modes_csv + ":" + std::to_string(lineno)));
    }
    stats = b.Finish();
  } else {
    CheckUser(!model.empty(), "stats: --data needs --model");
    std::unique_ptr<ModeStatsBuilder> b;
    int modes = 0;
    StreamModes(data, model, ReferenceFlags{}, neighborhood, rel, SceneOptionsOf(scene), &modes, [&](const ModeRow& r) {
      if (!b) b = std::make_unique<ModeStatsBuilder>(modes, so);
      b->Add(r);
    });
    CheckUser(b != nullptr, data + ": no edges");
    stats = b->Finish();
  }
  WriteModeStats(stats, out);
  WriteStatsCharts(stats, out, format);
  std::cerr << "stats: " << stats.edges << " edges -> " << out << "/stats.md\n";
  return 0;
}

}  // namespace modescope

#include "analysis/neighborhood_compare.h"
#include "analysis/rule_accuracy.h"

namespace modescope {

int RunNeighborhoods(int argc, char** argv) {
  cxxopts::Options opts("modescope neighborhoods", "Compares neighbourhood rules on a file or folder: neighbours per "
                                                   "agent, Jaccard overlap of the edge sets, modes under each rule and, with a "
                                                   "model, its ADE/FDE when its rollouts use each rule.");
  std::string data, model_path, rules_text = "radius:4,voronoi,voronoi+radius:4", out;
  int k = 20;
  uint64_t seed = 1;
  opts.add_options()
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("model", "checkpoint (for the mode distribution under each rule)", cxxopts::value(model_path))
      ("rules", "comma-separated rules; the first is the reference of the overlap", cxxopts::value(rules_text)->default_value(rules_text))
      ("out", "write the Markdown table to FILE", cxxopts::value(out))
      ("k", "samples per window for the ADE/FDE (0: skip them)", cxxopts::value(k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(seed)->default_value("1"))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << "\nExample: modescope neighborhoods --data assets/data/eth_ucy/zara1/test "
                 "--model assets/models/zara1-v1.pt\n";
    return 0;
  }
  CheckUser(!data.empty(), "neighborhoods: --data is required");
  std::vector<Neighborhood> rules;
  std::stringstream ss(rules_text);
  for (std::string item; std::getline(ss, item, ',');) rules.push_back(Neighborhood::Parse(item));
  CheckUser(!rules.empty(), "--rules: expected at least one rule");
  CheckUser(k >= 0, "--k: expected 0 or more samples, got " + std::to_string(k));
  SetComputeThreads(1);
  std::unique_ptr<Predictor> model;
  if (!model_path.empty()) model = std::make_unique<Predictor>(Predictor::Load(model_path));
  const auto summary = CompareNeighborhoods(LoadScenes(data), rules, model.get());
  std::vector<RuleAccuracy> accuracy;
  if (model && k > 0) {
    std::cerr << "neighborhoods: ADE/FDE with K = " << k << " under " << rules.size() << " rules\n";
    accuracy = AccuracyUnderRules(*model, BuildFolderWindows(data, model->Options().window), rules, k, seed);
  }
  std::ostringstream md;
  md << "| rule | edges | neighbours per agent | Jaccard with " << summary[0].rule << " |";
  if (model) for (int m = 0; m < model->Options().modes; ++m) md << " mode " << m + 1 << " |";
  if (!accuracy.empty()) md << " ADE/FDE per ped. | ADE/FDE joint | ADE/FDE K=1 |";
  md << "\n|---|---|---|---|";
  if (model) for (int m = 0; m < model->Options().modes; ++m) md << "---|";
  if (!accuracy.empty()) md << "---|---|---|";
  md << "\n";
  for (size_t i = 0; i < summary.size(); ++i) {
    const RuleSummary& r = summary[i];
    char buf[128];
    std::snprintf(buf, sizeof buf, "| %s | %ld | %.2f | %.3f |", r.rule.c_str(), r.edges, r.neighbors_per_agent,
                  r.jaccard_with_first);
    md << buf;
    long total = 0;
    for (long c : r.mode_counts) total += c;
    for (long c : r.mode_counts) {
      std::snprintf(buf, sizeof buf, " %.1f%% |", total ? 100.0 * c / total : 0.0);
      md << buf;
    }
    if (!accuracy.empty()) {
      const Metrics& m = accuracy[i].metrics;
      std::snprintf(buf, sizeof buf, " %.3f/%.3f | %.3f/%.3f | %.3f/%.3f |", m.ade_ped, m.fde_ped, m.ade_joint,
                    m.fde_joint, m.ade_k1, m.fde_k1);
      md << buf;
    }
    md << "\n";
  }
  std::cout << md.str();
  if (!out.empty()) WriteFileAtomically(out, md.str());
  return 0;
}

}  // namespace modescope
