// `modes` (the per-edge modes table) and `stats` (what the modes mean and when they shift).
#include <unistd.h>

#include <cstdio>
#include <cxxopts.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "analysis/edges_that_matter.h"
#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_outcomes.h"
#include "analysis/mode_stats.h"
#include "analysis/mode_table.h"
#include "analysis/reference_partition.h"
#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "viewer/command_help.h"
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
void AddReferenceFlags(cxxopts::Options& opts, ModeSource& r) {
  opts.add_options("Reference partition (instead of --model; docs/MODES.md)")
      ("reference", "label the edges with k-means on the standardised edge descriptors, fitted on this file "
       "or folder (a training split)", cxxopts::value(r.reference_fit))
      ("reference-frame", "the descriptors: world ([dp, dv]) or agent (distance, bearing, relative heading, closing "
       "speed; invariant to rotation and mirroring)", cxxopts::value<std::string>()->default_value("world"))
      ("reference-seed", "the k-means seed", cxxopts::value(r.reference_seed)->default_value("1"))
      ("reference-modes", "clusters (the models' mode count)", cxxopts::value(r.reference_modes)->default_value("3"));
}

// One source per --model, the rest of `source` (neighbourhood) shared.
std::vector<ModeSource> SourcesOf(const ModeSource& source, const std::vector<std::string>& models) {
  std::vector<ModeSource> sources;
  for (const std::string& m : models) {
    sources.push_back(source);
    sources.back().model_path = m;
  }
  return sources;
}

// How the runs were matched to the first: "modes: consensus of 3 runs ...".
void PrintConsensus(const ModeConsensus& c, const std::vector<std::string>& models) {
  std::fprintf(stderr, "modes: consensus of %zu runs, mean agreement %.3f\n", models.size(), c.mean_agreement);
  if (c.matter_edges >= 0)
    std::fprintf(stderr, "  on the %ld edges that matter in every run: mean agreement %.3f\n", c.matter_edges,
                 c.matter_mean_agreement);
  for (size_t m = 1; m < models.size(); ++m) {
    std::string map;
    for (size_t g = 0; g < c.relabel[m].second_to_first.size(); ++g)
      map += (g ? ", " : "") + std::to_string(g + 1) + "->" + std::to_string(c.relabel[m].second_to_first[g] + 1);
    std::fprintf(stderr, "  %s: its modes %s (the first run's numbers), %.1f %% of edges as the first run\n",
                 models[m].c_str(), map.c_str(), 100 * c.relabel[m].agreement);
  }
}

// The progress line of a scene: "modes: [i/n] NAME: E edges".
void ScenesProgress(size_t i, size_t n, const std::string& name, long edges) {
  std::fprintf(stderr, "modes: [%zu/%zu] %s: %ld edges\n", i + 1, n, name.c_str(), edges);
}

}  // namespace

int RunModes(int argc, char** argv) {
  cxxopts::Options opts("modescope modes", "Per-edge modes for every step of a file or folder: one row per (step, "
                                           "agent, neighbour) with the mode probabilities, the relation indicators and "
                                           "the edge's own effect on the forecast (effect_m, docs/MODES.md).");
  std::string data, out, format = "csv";
  ModeSource source;
  RelationOptions rel;
  SceneFlags scene;
  std::vector<std::string> models;
  double min_agreement = 0;
  AddSceneFlags(opts, scene);
  AddReferenceFlags(opts, source);
  opts.add_options()
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("model", "checkpoint; several (--model A --model B ...) of one recipe add each edge's consensus mode and "
                "the share of runs that agree (columns consensus_mode, agreement; modes relabelled to the first run's)",
       cxxopts::value(models))
      ("min-agreement", "with several models: keep only the edges on which at least this share of runs agree",
       cxxopts::value(min_agreement)->default_value("0"))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)",
       cxxopts::value(source.neighborhood))
      ("format", "csv or jsonl", cxxopts::value(format)->default_value("csv"))
      ("no-effect", "leave the effect_m column blank (it costs about what `effects` costs on the same data)")
      ("min-effect", "with several models: also the mean agreement over the edges whose effect_m is at least METRES "
                     "in every run", cxxopts::value(source.min_effect_m)->default_value("0.05"))
      ("out", "output file", cxxopts::value(out))
      ("h,help", "show this help");
  AddRelationFlags(opts, rel);
  auto args = opts.parse(argc, argv);
  source.effects = args.count("no-effect") == 0;
  if (HelpShown(opts, args, {
                     "modescope modes --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt --out modes.csv",
                     "modescope modes --data assets/data/eth_ucy/zara1/test --model assets/models/study/zara1-cv-rollout-single-s1.pt --model assets/models/study/zara1-cv-rollout-single-s2.pt --model assets/models/study/zara1-cv-rollout-single-s3.pt --out consensus.csv",
                     "modescope modes --data assets/data/eth_ucy/zara1/test --reference assets/data/eth_ucy/zara1/train --reference-seed 1 --out reference.csv   (then stats --modes reference.csv)",
                     "modescope modes --data assets/data/eth_ucy/zara1/test --reference assets/data/eth_ucy/zara1/train --reference-frame agent --out reference-agent.csv"}))
    return 0;
  CheckUser(!data.empty() && !out.empty(), "modes: --data and --out are required");
  CheckUser(models.empty() != source.reference_fit.empty(), "modes: give --model FILE or --reference TRAIN (not both)");
  CheckUser(source.reference_modes >= 1, "--reference-modes: expected at least 1");
  source.reference_frame = ParseReferenceFrame(args["reference-frame"].as<std::string>(), "--reference-frame");
  CheckUser(format == "csv" || format == "jsonl", "--format: expected csv or jsonl, got \"" + format + "\"");
  CheckUser(min_agreement >= 0 && min_agreement <= 1, "--min-agreement: expected a share in [0, 1]");
  CheckUser(min_agreement == 0 || models.size() >= 2, "--min-agreement: needs several --model runs");
  rel.Check();
  AtomicFile file(out);  // streamed: a scene's rows can outgrow memory
  int modes = 0;
  bool header = false;
  const bool consensus = models.size() >= 2;
  auto write = [&](const ModeRow& r) {
    if (!header && format == "csv") file.stream() << ModeCsvHeader(modes, consensus);
    header = true;
    if (consensus && r.agreement < min_agreement) return;
    file.stream() << (format == "csv" ? ToCsv(r) : ToJsonLine(r));
  };
  SetComputeThreads(1);
  if (consensus) {
    StreamConsensusModeRows(
        data, SourcesOf(source, models), rel, SceneOptionsOf(scene), [&](int m) { modes = m; },
        [&](const ModeConsensus& c) { PrintConsensus(c, models); }, write, ScenesProgress);
  } else {
    if (!models.empty()) source.model_path = models[0];
    StreamModeRows(data, source, rel, SceneOptionsOf(scene), [&](int m) { modes = m; }, write, ScenesProgress);
  }
  if (!header && format == "csv") file.stream() << ModeCsvHeader(modes, consensus);
  file.Commit();
  std::cerr << "modes: -> " << out << "\n";
  return 0;
}

int RunStats(int argc, char** argv) {
  cxxopts::Options opts("modescope stats", "Mode distribution per scenario A-D (paper Fig. 5), mode labels, mode "
                                           "transitions and what changes with them (Fig. 7), per-frame shares.");
  std::string modes_csv, data, out, format = "png";
  ModeSource source;
  RelationOptions rel;
  StatsOptions so;
  SceneFlags scene;
  std::vector<std::string> models;
  double min_agreement = 1;
  AddSceneFlags(opts, scene);
  opts.add_options()
      ("modes", "a table written by `modescope modes` (CSV)", cxxopts::value(modes_csv))
      ("resamples", "bootstrap resamples of whole agent-neighbour tracks (intervals)",
       cxxopts::value(so.bootstrap.resamples)->default_value("1000"))
      ("level", "confidence level of the intervals", cxxopts::value(so.bootstrap.level)->default_value("0.95"))
      ("permutations", "permutations of the association test (0: no test)", cxxopts::value(so.permutations)->default_value("1000"))
      ("seed", "seed of the bootstrap and permutation draws", cxxopts::value(so.bootstrap.seed)->default_value("1"))
      ("data", "or: trajectory file or folder (with --model)", cxxopts::value(data))
      ("model", "checkpoint; several of one recipe: the statistics of each edge's consensus mode, on all edges "
                "and in agreed/ on the edges where at least --min-agreement of the runs agree",
       cxxopts::value(models))
      ("min-agreement", "with several models (or a consensus table): the share of runs that must agree for an edge "
                        "to count as agreed", cxxopts::value(min_agreement)->default_value("1"))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)",
       cxxopts::value(source.neighborhood))
      ("out", "output folder", cxxopts::value(out))
      ("format", "charts as png, svg or pdf (vector graphics, text as text)", cxxopts::value(format)->default_value("png"))
      ("min-effect", "every table also on the edges that matter, those whose effect_m (the edge's own effect on the "
                     "forecast) is at least METRES: matter/ and a side-by-side section of stats.md; 0: all edges only",
       cxxopts::value<double>()->default_value("0.05"))
      ("h,help", "show this help");
  AddRelationFlags(opts, rel);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope stats --modes modes.csv --out stats/",
                     "modescope stats --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt --out stats/"}))
    return 0;
  CheckUser(!out.empty(), "stats: --out DIR is required");
  CheckChartFormat(format);
  CheckUser(modes_csv.empty() != data.empty(), "stats: give --modes FILE, or --data with --model");
  rel.Check();
  so.Check();
  CheckUser(min_agreement > 0 && min_agreement <= 1, "--min-agreement: expected a share in (0, 1]");
  EdgeEffectCounts effect_counts;
  effect_counts.min_effect_m = args["min-effect"].as<double>();
  CheckMinEffect(effect_counts.min_effect_m);
  const bool by_effect = effect_counts.min_effect_m > 0;
  source.min_effect_m = effect_counts.min_effect_m;
  // One builder for all edges; with a consensus, each edge counts in its consensus mode and a second
  // builder takes the agreed edges only.
  std::unique_ptr<ModeStatsBuilder> all, agreed, matter;
  // With the data at hand, what follows each mode in it (analysis/mode_outcomes.h).
  std::unique_ptr<ModeOutcomesBuilder> outcomes;
  std::vector<Scene> scenes;
  std::map<std::string, const Scene*> scene_named;
  if (!data.empty()) scenes = LoadScenes(data, SceneOptionsOf(scene));
  for (const Scene& sc : scenes) scene_named[sc.name] = &sc;
  // One model with the data: every edge's effects in one pass, before the rows, which take their
  // effect_m from it (the effects tables and the rows' effect_m would otherwise be two passes).
  const bool one_model = !scenes.empty() && models.size() == 1;
  std::optional<Predictor> effects_model;
  std::optional<ModeEffects> effects, effects_matter;
  std::vector<OwnEffects> own;
  std::map<std::string, size_t> scene_index;
  for (size_t i = 0; i < scenes.size(); ++i) scene_index[scenes[i].name] = i;
  if (!scenes.empty()) SetComputeThreads(1);  // once, before any LibTorch work
  if (one_model) {
    effects_model = Predictor::Load(models[0]);
    {
      std::fprintf(stderr, "stats: effects of every edge (modescope effects)\n");
      EffectsOptions eo;
      eo.relation = rel;
      eo.bootstrap = so.bootstrap;
      // Every edge's effects, and (--min-effect) those of the edges that matter apart.
      ModeEffectsBuilder every(effects_model->Options().modes, eo), mattering(effects_model->Options().modes, eo);
      own.assign(1, OwnEffects{});
      ForEachEffectRow(
          *effects_model, scenes, eo,
          [&](const EffectRow& row) {
            every.Add(row);
            own.back().Add(row);
            if (by_effect && row.effect.back().final_m >= effect_counts.min_effect_m) mattering.Add(row);
          },
          [&](size_t i, size_t n, const std::string&, long) {
            if (i + 1 < n) own.emplace_back();
          });
      own.resize(scenes.size());
      effects = every.Finish();
      effects_matter = mattering.Finish();
    }
  }
  bool consensus = false;
  long edges = 0;
  auto start = [&](int modes) {
    all = std::make_unique<ModeStatsBuilder>(modes, so);
    agreed = std::make_unique<ModeStatsBuilder>(modes, so);
    matter = std::make_unique<ModeStatsBuilder>(modes, so);
    if (!scenes.empty()) outcomes = std::make_unique<ModeOutcomesBuilder>(modes, so.bootstrap, rel.standing_mps);
  };
  auto add = [&](const ModeRow& r) {
    ++edges;
    ModeRow c = r;
    if (!own.empty()) c.effect_m = own[scene_index.at(r.scene)].At(r.step, r.agent, r.neighbor);
    if (r.consensus >= 0) {
      consensus = true;
      c.mode = r.consensus;
      if (r.agreement >= min_agreement - 1e-9) agreed->Add(c);
    }
    all->Add(c);
    if (by_effect) {
      effect_counts.Add(c.effect_m);
      if (effect_counts.Matters(c.effect_m)) matter->Add(c);
    }
    if (outcomes) outcomes->Add(*scene_named.at(c.scene), c);
  };
  if (!modes_csv.empty()) {
    CheckUser(models.empty(), "stats: give --modes FILE, or --data with --model");
    // Rows carry their step: transitions join an edge's rows at consecutive steps.
    ReadModeCsv(modes_csv, start, add);
  } else {
    CheckUser(!models.empty(), "stats: --data needs --model");
    if (models.size() == 1) {
      source.model_path = models[0];
      source.effects = false;  // effect_m from the effects pass above
      StreamModeRows(scenes, source, rel, SceneOptionsOf(scene), start, add, ScenesProgress);
    } else {
      StreamConsensusModeRows(scenes, SourcesOf(source, models), rel, SceneOptionsOf(scene), start,
                              [&](const ModeConsensus& c) { PrintConsensus(c, models); }, add, ScenesProgress);
    }
    CheckUser(edges > 0, data + ": no edges");
  }
  const ModeStats stats = all->Finish();
  OutputFolder folder(out);  // the tables and charts land together or not at all
  const std::string md = WriteModeStats(stats, folder.path());
  WriteStatsCharts(stats, folder.path(), format);
  if (outcomes) {
    const ModeOutcomes o = outcomes->Finish();
    std::string all_md = md + "\n" + ToMarkdown(o);
    WriteFileAtomically(folder.File("outcomes.json"), ToJson(o));
    WriteFileAtomically(folder.File("outcomes.md"), ToMarkdown(o));
    if (effects) {
      // One model: what each mode does to its forecast, and the labels by effect beside the scenarios'.
      const ModeEffects& e = *effects;
      const ModeEffects& em = *effects_matter;
      const bool matter_labels = by_effect && em.edges > 0;
      if (e.edges > 0) {
        WriteFileAtomically(folder.File("effects.json"), ToJson(e));
        WriteFileAtomically(folder.File("effects.md"), ToMarkdown(e));
        all_md += std::string("\n## Labels by scenario and by effect\n\n| mode | by scenario | by effect |") +
                  (matter_labels ? " by effect, on the edges that matter |" : "") +
                  " held in every mode (a second view) |\n|---|---|---|" + (matter_labels ? "---|" : "") + "---|\n";
        for (int g = 0; g < e.modes; ++g)
          all_md += "| " + std::to_string(g + 1) + " | " + stats.labels[g] + " | " + e.labels[g] + " | " +
                    (matter_labels ? em.labels[g] + " | " : "") + e.held_labels[g] + " |\n";
        all_md += "\nBy effect: " + std::string(kEffectLabelRule) + " (effects.md).\n";
      }
      if (by_effect && e.edges > 0) {
        std::filesystem::create_directories(folder.path() + "/matter");
        WriteFileAtomically(folder.File("matter/effects.json"), ToJson(em));
        WriteFileAtomically(folder.File("matter/effects.md"), ToMarkdown(em));
      }
    }
    WriteFileAtomically(folder.File("stats.md"), all_md);
  }
  if (by_effect && effect_counts.matter + effect_counts.nothing > 0) {
    const ModeStats on_matter = matter->Finish();
    const std::string sub = folder.path() + "/matter";
    std::filesystem::create_directories(sub);
    WriteModeStats(on_matter, sub);
    WriteStatsCharts(on_matter, sub, format);
    const std::string side = SideBySideMarkdown(stats, on_matter, effect_counts);
    WriteFileAtomically(folder.File("stats.md"), ReadTextFile(folder.File("stats.md"), "stats.md") + "\n" + side);
    std::fprintf(stderr, "stats: %ld of %ld edges matter (effect >= %.3f m), %ld unmeasured -> %s/matter/stats.md\n",
                 effect_counts.matter, stats.edges, effect_counts.min_effect_m, effect_counts.unknown, out.c_str());
  }
  if (consensus) {
    const ModeStats on_agreed = agreed->Finish();
    const std::string sub = folder.path() + "/agreed";
    std::filesystem::create_directories(sub);
    WriteModeStats(on_agreed, sub);
    WriteStatsCharts(on_agreed, sub, format);
    std::fprintf(stderr, "stats: consensus modes; %ld of %ld edges agreed by at least %.0f %% of the runs -> %s/agreed/stats.md\n",
                 on_agreed.edges, stats.edges, 100 * min_agreement, out.c_str());
  }
  folder.Commit();
  std::cerr << "stats: " << stats.edges << " edges -> " << out << "/stats.md\n";
  return 0;
}

}  // namespace modescope
