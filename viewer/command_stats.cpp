// `stats`: what the modes mean and when they shift; parses and calls WriteStats (viewer/stats_job.h).
#include <cxxopts.hpp>

#include "analysis/mode_stats.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/mode_flags.h"
#include "viewer/scene_flags.h"
#include "viewer/stats_job.h"

namespace modescope {

int RunStats(int argc, char** argv) {
  cxxopts::Options opts("modescope stats", "Mode distribution per scenario A-D (paper Fig. 5), mode labels, mode "
                                           "transitions and what changes with them (Fig. 7), per-frame shares.");
  StatsJob job;
  SceneFlags scene;
  AddSceneFlags(opts, scene);
  opts.add_options()
      ("modes", "a table written by `modescope modes` (CSV)", cxxopts::value(job.modes_csv))
      ("resamples", "bootstrap resamples of whole agent-neighbour tracks (intervals)",
       cxxopts::value(job.stats.bootstrap.resamples)->default_value("1000"))
      ("level", "confidence level of the intervals", cxxopts::value(job.stats.bootstrap.level)->default_value("0.95"))
      ("permutations", "permutations of the association test (0: no test)", cxxopts::value(job.stats.permutations)->default_value("1000"))
      ("seed", "seed of the bootstrap and permutation draws", cxxopts::value(job.stats.bootstrap.seed)->default_value("1"))
      ("data", "or: trajectory file or folder (with --model)", cxxopts::value(job.data))
      ("model", "checkpoint; several of one recipe: the statistics of each edge's consensus mode, on all edges "
                "and in agreed/ on the edges where at least --min-agreement of the runs agree",
       cxxopts::value(job.models))
      ("min-agreement", "with several models (or a consensus table): the share of runs that must agree for an edge "
                        "to count as agreed", cxxopts::value(job.min_agreement)->default_value("1"))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)",
       cxxopts::value(job.source.neighborhood))
      ("out", "output folder", cxxopts::value(job.out))
      ("format", "charts as png, svg or pdf (vector graphics, text as text)", cxxopts::value(job.format)->default_value("png"))
      ("min-effect", "every table also on the edges that matter, those whose effect_m (the edge's own effect on the "
                     "forecast) is at least METRES: matter/ and a side-by-side section of stats.md; 0: all edges only",
       cxxopts::value(job.min_effect_m)->default_value("0.05"))
      ("h,help", "show this help");
  AddRelationFlags(opts, job.relation);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope stats --modes modes.csv --out stats/",
                     "modescope stats --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt --out stats/"}))
    return 0;
  job.scene = SceneOptionsOf(scene);
  WriteStats(job);
  return 0;
}

}  // namespace modescope
