// `modes`: the per-edge modes table (`stats`, what the modes mean: command_stats.cpp).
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

#include "model/compute_threads.h"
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
#include "viewer/mode_flags.h"
#include "viewer/scene_flags.h"
#include "viewer/stats_charts.h"

namespace modescope {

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
  const bool consensus = models.size() >= 2;
  ColumnTable<ModeRow> columns;  // known once the mode count is
  bool header = false;
  auto on_modes = [&](int m) { columns = ModeTableColumns(m, consensus); };
  auto write = [&](const ModeRow& r) {
    if (!header && format == "csv") file.stream() << CsvHeader(columns);
    header = true;
    if (consensus && r.agreement < min_agreement) return;
    file.stream() << (format == "csv" ? CsvLine(columns, r) : JsonLine(columns, r));
  };
  SetComputeThreads(1);
  if (consensus) {
    StreamConsensusModeRows(
        data, SourcesOf(source, models), rel, SceneOptionsOf(scene), on_modes,
        [&](const ModeConsensus& c) { PrintConsensus(c, models); }, write, ScenesProgress);
  } else {
    if (!models.empty()) source.model_path = models[0];
    StreamModeRows(data, source, rel, SceneOptionsOf(scene), on_modes, write, ScenesProgress);
  }
  if (!header && format == "csv") file.stream() << CsvHeader(columns);
  file.Commit();
  std::cerr << "modes: -> " << out << "\n";
  return 0;
}


}  // namespace modescope
