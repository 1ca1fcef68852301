// `modes`: the per-edge modes table (`stats`, what the modes mean: command_stats.cpp).
#include <cxxopts.hpp>
#include <iostream>

#include "model/compute_threads.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/mode_flags.h"
#include "viewer/mode_table_file.h"
#include "viewer/scene_flags.h"

namespace modescope {

int RunModes(int argc, char** argv) {
  cxxopts::Options opts("modescope modes", "Per-edge modes for every step of a file or folder: one row per (step, "
                                           "agent, neighbour) with the mode probabilities, the relation indicators and "
                                           "the edge's own effect on the forecast (effect_m, docs/MODES.md).");
  ModeTableJob job;
  ModeSource& source = job.source;
  SceneFlags scene;
  AddSceneFlags(opts, scene);
  AddReferenceFlags(opts, source);
  opts.add_options()
      ("data", "trajectory file or folder", cxxopts::value(job.data))
      ("model", "checkpoint; several (--model A --model B ...) of one recipe add each edge's consensus mode and "
                "the share of runs that agree (columns consensus_mode, agreement; modes relabelled to the first run's)",
       cxxopts::value(job.models))
      ("min-agreement", "with several models: keep only the edges on which at least this share of runs agree",
       cxxopts::value(job.min_agreement)->default_value("0"))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)",
       cxxopts::value(source.neighborhood))
      ("format", "csv or jsonl", cxxopts::value(job.format)->default_value("csv"))
      ("no-effect", "leave the effect_m column blank (it costs about what `effects` costs on the same data)")
      ("min-effect", "with several models: also the mean agreement over the edges whose effect_m is at least METRES "
                     "in every run", cxxopts::value(source.min_effect_m)->default_value("0.05"))
      ("out", "output file", cxxopts::value(job.out))
      ("h,help", "show this help");
  AddRelationFlags(opts, job.relation);
  auto args = opts.parse(argc, argv);
  source.effects = args.count("no-effect") == 0;
  if (HelpShown(opts, args, {
                     "modescope modes --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt --out modes.csv",
                     "modescope modes --data assets/data/eth_ucy/zara1/test --model assets/models/study/zara1-cv-rollout-single-s1.pt --model assets/models/study/zara1-cv-rollout-single-s2.pt --model assets/models/study/zara1-cv-rollout-single-s3.pt --out consensus.csv",
                     "modescope modes --data assets/data/eth_ucy/zara1/test --reference assets/data/eth_ucy/zara1/train --reference-seed 1 --out reference.csv   (then stats --modes reference.csv)",
                     "modescope modes --data assets/data/eth_ucy/zara1/test --reference assets/data/eth_ucy/zara1/train --reference-frame agent --out reference-agent.csv"}))
    return 0;
  source.reference_frame = ParseReferenceFrame(args["reference-frame"].as<std::string>(), "--reference-frame");
  job.scene = SceneOptionsOf(scene);
  SetComputeThreads(1);
  WriteModeTable(job);
  std::cerr << "modes: -> " << job.out << "\n";
  return 0;
}

}  // namespace modescope
