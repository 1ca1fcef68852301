#include "viewer/mode_flags.h"

#include <cstdio>

namespace modescope {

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

}  // namespace modescope
