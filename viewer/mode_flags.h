#pragma once
// The flags and progress lines `modes` and `stats` share: the relation thresholds, the reference
// partition, one mode source per --model, the consensus summary.
#include <cxxopts.hpp>
#include <string>
#include <vector>

#include "analysis/mode_consensus.h"
#include "analysis/mode_table.h"
#include "analysis/relation.h"

namespace modescope {

void AddRelationFlags(cxxopts::Options& opts, RelationOptions& r);
// The reference partition instead of a model (--reference TRAIN): k-means fitted on TRAIN's edges.
void AddReferenceFlags(cxxopts::Options& opts, ModeSource& r);
// One source per --model, the rest of `source` (neighbourhood) shared.
std::vector<ModeSource> SourcesOf(const ModeSource& source, const std::vector<std::string>& models);
// How the runs were matched to the first: "modes: consensus of 3 runs ...".
void PrintConsensus(const ModeConsensus& c, const std::vector<std::string>& models);
// The progress line of a scene: "modes: [i/n] NAME: E edges".
void ScenesProgress(size_t i, size_t n, const std::string& name, long edges);

}  // namespace modescope
